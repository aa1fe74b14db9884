// glTF 2.0 through assimp (docs/scene.md, "glTF"): one part per mesh primitive a node
// places, in the scene's frame, with COLOR_0 times baseColorFactor as its colours. Assimp
// reads the files through GltfFiles below, so that a buffer is read only from a regular
// file within the memory budget (a buffer URI naming a FIFO would hang the read).
#include <assimp/BaseImporter.h>
#include <assimp/importerdesc.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>

#include <sys/stat.h>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <vector>

#include "AssimpChecks.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/scene/MeshImport.hpp"
#include "phongdiff/scene/PolygonTriangulator.hpp"

namespace phongdiff::scene {

namespace {

// What assimp and we hold per byte of the files read, rounded up: our copy of the bytes,
// assimp's decoded buffers and meshes, and our mesh.
constexpr std::uint64_t kGltfBytesPerFileByte = 6;
// The node tree is walked without recursion, but a file could still ask for a very deep one.
constexpr std::size_t kMaxNodeDepth = 1024;

class MemoryStream : public Assimp::IOStream {
 public:
  explicit MemoryStream(std::string bytes) : bytes_(std::move(bytes)) {}
  size_t Read(void* buffer, size_t size, size_t count) override {
    if (size == 0) return 0;
    const std::size_t n = std::min(count, (bytes_.size() - pos_) / size);
    std::memcpy(buffer, bytes_.data() + pos_, n * size);
    pos_ += n * size;
    return n;
  }
  size_t Write(const void*, size_t, size_t) override { return 0; }
  aiReturn Seek(size_t offset, aiOrigin origin) override {
    const std::size_t base = origin == aiOrigin_SET   ? 0
                             : origin == aiOrigin_CUR ? pos_
                                                      : bytes_.size();
    if (offset > bytes_.size() - std::min(base, bytes_.size())) return aiReturn_FAILURE;
    pos_ = base + offset;
    return aiReturn_SUCCESS;
  }
  size_t Tell() const override { return pos_; }
  size_t FileSize() const override { return bytes_.size(); }
  void Flush() override {}

 private:
  std::string bytes_;
  std::size_t pos_ = 0;
};

std::uint32_t littleEndian32(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(b[at + k]);
  return v;
}

void setLittleEndian32(std::string& b, std::size_t at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) b[at + k] = static_cast<char>((v >> (8 * k)) & 0xff);
}

constexpr std::uint32_t kGlbJsonChunk = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kGlbBinChunk = 0x004E4942;   // "BIN\0"
constexpr std::size_t kGlbHeaderBytes = 12, kGlbChunkHeaderBytes = 8;

// A GLB whose JSON chunk length is not a multiple of 4 with its BIN chunk right after it,
// as some writers (trimesh before 2020) left them: the format asks for the JSON to be
// padded with spaces, and assimp, which skips to the next multiple of 4, then misses the
// BIN chunk. Padded here, the file reads as its writer meant. True when it was changed.
bool padGlbJsonChunk(std::string& b) {
  if (b.size() < kGlbHeaderBytes + kGlbChunkHeaderBytes || b.compare(0, 4, "glTF") != 0 ||
      littleEndian32(b, 4) != 2 || littleEndian32(b, 16) != kGlbJsonChunk)
    return false;
  const std::uint64_t json = littleEndian32(b, 12);
  const std::uint64_t next = kGlbHeaderBytes + kGlbChunkHeaderBytes + json;
  if (json % 4 == 0 || next + kGlbChunkHeaderBytes > b.size() ||
      littleEndian32(b, static_cast<std::size_t>(next) + 4) != kGlbBinChunk)
    return false;
  const std::size_t pad = static_cast<std::size_t>(4 - json % 4);
  b.insert(static_cast<std::size_t>(next), pad, ' ');
  setLittleEndian32(b, 12, static_cast<std::uint32_t>(json + pad));
  setLittleEndian32(b, 8, static_cast<std::uint32_t>(b.size()));
  return true;
}

// A GLB's declared lengths against the file's: assimp allocates a chunk's declared length
// before it reads, so a 300-byte file declaring a 1.3 GB JSON chunk would take 1.3 GB.
void checkGlbLengths(const std::string& b, const std::string& path) {
  if (b.size() < kGlbHeaderBytes + kGlbChunkHeaderBytes)
    throw core::InputError(path, "header", "expected a GLB header and a JSON chunk header");
  std::uint64_t at = kGlbHeaderBytes;
  for (int chunk = 0; at + kGlbChunkHeaderBytes <= b.size(); ++chunk) {
    const std::uint64_t length = littleEndian32(b, static_cast<std::size_t>(at));
    const std::uint64_t left = b.size() - at - kGlbChunkHeaderBytes;
    if (length > left)
      throw core::InputError(path, "chunk " + std::to_string(chunk),
                             "declares " + std::to_string(length) + " bytes, the file holds " +
                                 std::to_string(left) + " after its header");
    at += kGlbChunkHeaderBytes + (length + 3) / 4 * 4;
  }
}

// The files assimp opens, each read whole by readTextFile (regular files only, within the
// budget); what went wrong is kept to be reported instead of assimp's words for it.
class GltfFiles : public Assimp::IOSystem {
 public:
  explicit GltfFiles(std::string mainFile) : mainFile_(std::move(mainFile)) {}
  bool Exists(const char* path) const override {
    struct stat st {};
    return ::stat(path, &st) == 0 && S_ISREG(st.st_mode);
  }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* path, const char* mode) override {
    if (mode == nullptr || std::strchr(mode, 'w') != nullptr || std::strchr(mode, 'a') != nullptr)
      return nullptr;  // nothing is written
    try {
      std::string bytes = readTextFile(path);
      read_ += bytes.size();
      core::MemoryBudget::require(core::MemoryBudget::product(read_, kGltfBytesPerFileByte),
                                  "importing " + std::to_string(read_) + " bytes of glTF files",
                                  path);
      if (path == mainFile_ && bytes.size() >= 8 && bytes.compare(0, 4, "glTF") == 0) {
        glbVersion_ = littleEndian32(bytes, 4);
        padded_ = padGlbJsonChunk(bytes) || padded_;
        if (glbVersion_ == 2) checkGlbLengths(bytes, path);
      }
      return new MemoryStream(std::move(bytes));
    } catch (const core::InputError& e) {
      if (!failure_) failure_ = e;
      return nullptr;
    }
  }
  void Close(Assimp::IOStream* stream) override { delete stream; }
  const std::optional<core::InputError>& failure() const { return failure_; }
  bool padded() const { return padded_; }
  std::uint32_t glbVersion() const { return glbVersion_; }  // 0: not a GLB

 private:
  std::string mainFile_;
  std::uint64_t read_ = 0;
  bool padded_ = false;
  std::uint32_t glbVersion_ = 0;
  std::optional<core::InputError> failure_;
};

// The node tree and the material indices, which the walk below follows.
void validateNodes(const aiScene& s, const std::string& path) {
  for (unsigned m = 0; m < s.mNumMaterials; ++m)
    if (s.mMaterials == nullptr || s.mMaterials[m] == nullptr)
      throw core::InputError(path, "material " + std::to_string(m), "expected a material");
  for (unsigned m = 0; m < s.mNumMeshes; ++m)
    if (s.mMeshes[m]->mMaterialIndex >= s.mNumMaterials)
      throw core::InputError(path, "mesh " + std::to_string(m),
                             "expected a material index in range");
  if (s.mRootNode == nullptr) throw core::InputError(path, "", "expected a node tree");
}

glm::dmat4 toGlm(const aiMatrix4x4& m) {
  // aiMatrix4x4 is row-major (a1 a2 a3 a4 the first row), glm column-major.
  return glm::dmat4(m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3, m.a4,
                    m.b4, m.c4, m.d4);
}

// The material's colour, and whether it says more than a Phong model can use.
struct MaterialUse {
  glm::dvec3 baseColor{1.0};
  std::vector<std::string> ignored;
};

MaterialUse materialUse(const aiMaterial& m, bool fromFile) {
  MaterialUse use;
  aiColor4D c(1, 1, 1, 1);
  if (m.Get(AI_MATKEY_BASE_COLOR, c) == aiReturn_SUCCESS ||
      m.Get(AI_MATKEY_COLOR_DIFFUSE, c) == aiReturn_SUCCESS)
    use.baseColor = glm::clamp(glm::dvec3(c.r, c.g, c.b), glm::dvec3(0.0), glm::dvec3(1.0));
  if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b))
    use.baseColor = glm::dvec3(1.0);
  if (!fromFile) return use;  // assimp's own: nothing to ignore
  use.ignored.push_back("metallic/roughness");
  for (int t = aiTextureType_DIFFUSE; t <= AI_TEXTURE_TYPE_MAX; ++t)
    if (m.GetTextureCount(static_cast<aiTextureType>(t)) > 0) {
      use.ignored.push_back("textures");
      break;
    }
  aiColor4D e(0, 0, 0, 0);
  if (m.Get(AI_MATKEY_COLOR_EMISSIVE, e) == aiReturn_SUCCESS && (e.r > 0 || e.g > 0 || e.b > 0))
    use.ignored.push_back("emissive");
  return use;
}

class PartBuilder {
 public:
  PartBuilder(const aiScene& s, const std::string& path, MeshFile& file)
      : scene_(s), path_(path), file_(file) {}

  void walk() {
    struct Visit {
      const aiNode* node;
      glm::dmat4 transform;
      std::size_t depth;
    };
    std::vector<Visit> stack{{scene_.mRootNode, toGlm(scene_.mRootNode->mTransformation), 0}};
    while (!stack.empty()) {
      const Visit v = stack.back();
      stack.pop_back();
      if (v.depth > kMaxNodeDepth)
        throw core::InputError(
            path_, "node '" + std::string(v.node->mName.C_Str()) + "'",
            "expected nodes nested at most " + std::to_string(kMaxNodeDepth) + " deep");
      for (unsigned k = 0; k < v.node->mNumMeshes; ++k) add(*v.node, k, v.transform);
      // Children pushed last first, so that they are visited in the file's order.
      for (unsigned c = v.node->mNumChildren; c-- > 0;) {
        const aiNode* child = v.node->mChildren[c];
        if (child != nullptr)
          stack.push_back({child, v.transform * toGlm(child->mTransformation), v.depth + 1});
      }
    }
  }

 private:
  void add(const aiNode& node, unsigned k, const glm::dmat4& transform) {
    const unsigned index = node.mMeshes[k];
    if (index >= scene_.mNumMeshes)
      throw core::InputError(path_, "node '" + std::string(node.mName.C_Str()) + "'",
                             "mesh index " + std::to_string(index) + " out of range");
    const aiMesh& am = *scene_.mMeshes[index];
    // Assimp's glTF importer appends one material of its own (white), for primitives
    // without one.
    const bool fromFile = am.mMaterialIndex + 1 < scene_.mNumMaterials;
    const MaterialUse material = materialUse(*scene_.mMaterials[am.mMaterialIndex], fromFile);
    for (const std::string& what : material.ignored) ignored_.push_back(what);
    MeshPart part;
    part.name = node.mName.length > 0 ? node.mName.C_Str()
                : am.mName.length > 0 ? am.mName.C_Str()
                                      : "mesh" + std::to_string(index);
    Mesh& mesh = part.mesh;
    const bool colored = am.HasVertexColors(0);
    const bool tinted = material.baseColor != glm::dvec3(1.0);
    for (unsigned v = 0; v < am.mNumVertices; ++v) {
      const aiVector3D& p = am.mVertices[v];
      const glm::dvec3 world(transform * glm::dvec4(p.x, p.y, p.z, 1.0));
      if (!std::isfinite(world.x) || !std::isfinite(world.y) || !std::isfinite(world.z))
        throw core::InputError(path_, "node '" + part.name + "', vertex " + std::to_string(v),
                               "expected a finite position after the node transforms");
      mesh.positions.push_back(world);
      if (colored || tinted) {
        glm::dvec3 c(1.0);
        if (colored)
          c = glm::clamp(glm::dvec3(am.mColors[0][v].r, am.mColors[0][v].g, am.mColors[0][v].b),
                         glm::dvec3(0.0), glm::dvec3(1.0));
        mesh.colors.push_back(c * material.baseColor);
      }
    }
    // A mirroring transform turns the winding over; glTF asks for it to be turned back.
    const bool mirrored = glm::determinant(glm::dmat3(transform)) < 0.0;
    for (unsigned f = 0; f < am.mNumFaces; ++f) {
      const aiFace& face = am.mFaces[f];
      if (face.mNumIndices == 1) ++file_.summary.points;
      if (face.mNumIndices == 2) ++file_.summary.lines;
      if (face.mNumIndices < 3) continue;
      corners_.assign(face.mIndices, face.mIndices + face.mNumIndices);
      if (mirrored) std::reverse(corners_.begin(), corners_.end());
      triangulator_.triangulate(mesh.positions, corners_, mesh.triangles, file_.summary);
    }
    file_.parts.push_back(std::move(part));
  }

 public:
  // One note for the whole file: which PBR properties were ignored.
  void note() {
    if (ignored_.empty()) return;
    std::string list;
    for (const char* what : {"metallic/roughness", "textures", "emissive"})
      if (std::find(ignored_.begin(), ignored_.end(), what) != ignored_.end())
        list += (list.empty() ? "" : ", ") + std::string(what);
    file_.summary.note("glTF materials: baseColorFactor is the object colour; " + list +
                       " ignored (the model here is Phong)");
  }

 private:
  const aiScene& scene_;
  const std::string& path_;
  MeshFile& file_;
  std::vector<std::string> ignored_;
  std::vector<unsigned> corners_;
  PolygonTriangulator triangulator_;
};

}  // namespace

// One of assimp's glTF importers by its name ("glTF2 Importer", "glTF Importer").
Assimp::BaseImporter& importerNamed(const Assimp::Importer& importer, const char* name,
                                    const std::string& path) {
  for (std::size_t i = 0; i < importer.GetImporterCount(); ++i) {
    const aiImporterDesc* d = importer.GetImporterInfo(i);
    if (d != nullptr && std::strcmp(d->mName, name) == 0) return *importer.GetImporter(i);
  }
  throw core::InputError(path, "", std::string("expected an assimp with its ") + name);
}

// The file read by assimp's glTF 2.0 importer, else by its glTF 1.0 one, and by no other.
// Through Importer::ReadFile a file both refuse would go on to every importer by signature
// (a .gltf holding a damaged PLY header then ran assimp's PLY reader for minutes). Read
// as it is: glTF's primitives are already points, lines and triangles, which the parts
// take face by face (no post-processing, which only an Importer's own scene could have).
std::unique_ptr<aiScene> readGltfScene(Assimp::Importer& importer, GltfFiles& files,
                                       const std::string& path) {
  std::string error;
  for (const char* name : {"glTF2 Importer", "glTF Importer"}) {
    Assimp::BaseImporter& reader = importerNamed(importer, name, path);
    reader.SetupProperties(&importer);
    std::unique_ptr<aiScene> scene(reader.ReadFile(&importer, path, &files));
    // The glTF 1.0 importer gives a 2.0 file it cannot read an empty scene, no error.
    if (scene && scene->mRootNode != nullptr) return scene;
    if (files.failure()) throw *files.failure();  // ours: a budget, a length, a missing file
    if (error.empty() || (files.glbVersion() == 1 && !reader.GetErrorText().empty()))
      error = reader.GetErrorText();
  }
  if (files.glbVersion() == 1)
    throw core::InputError(path, "", "glTF 1.0 binary (KHR_binary_glTF): assimp: " + error);
  throw core::InputError(path, "", "assimp: " + error);
}

MeshFile importGltf(const std::string& path) {
  Assimp::Importer importer;
  auto* files = new GltfFiles(path);  // the importer owns and deletes it
  importer.SetIOHandler(files);
  const std::unique_ptr<aiScene> scene = readGltfScene(importer, *files, path);
  const aiScene* s = scene.get();
  detail::validateAssimpScene(*s, path);
  validateNodes(*s, path);
  MeshFile file;
  PartBuilder builder(*s, path, file);
  builder.walk();
  builder.note();
  if (files->padded())
    file.summary.note("GLB: the JSON chunk was not padded to 4 bytes; read as if it were");
  return file;
}

}  // namespace phongdiff::scene
