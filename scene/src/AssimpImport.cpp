// STL through assimp: its binary variant is not worth a reader of our own, and it has no
// line numbers to report anyway. PLY went through assimp too until fuzzing found its
// reader corrupting the heap on some files; it is ours now (PlyReader.cpp) and only
// shares the memory budget here. Assimp believes what a file says (header counts, face
// indices), so the file is checked before assimp reads it and what assimp returns is
// checked before its post-processing runs on it.
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "PlyHeader.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/scene/MeshImport.hpp"

namespace phongdiff::scene {

namespace {

// What assimp and we hold per vertex and per face while importing, rounded up: assimp's
// vertex, normal and colour (40 bytes) and its PLY element instance (~100), our position,
// colour, normal (72) and merge map entry (~64); assimp's face (16 + 12 of indices, ~8 of
// PLY list), our triangle (12).
constexpr std::uint64_t kImportBytesPerVertex = 288;
constexpr std::uint64_t kImportBytesPerFace = 64;

bool startsWithSolid(const std::string& bytes) {
  const std::size_t first = bytes.find_first_not_of(" \t\r\n");
  return first != std::string::npos && bytes.compare(first, 5, "solid") == 0;
}

// Binary STL: an 80-byte header, a 32-bit triangle count, 50 bytes per triangle. Assimp
// takes a file as binary when count * 50 + 84 equals its size in 32-bit arithmetic, so
// a count that wraps around would make it allocate gigabytes for an 88-byte file.
detail::PlyCounts checkStlSize(const std::string& bytes, const std::string& path) {
  if (bytes.size() < 84) {
    if (startsWithSolid(bytes)) return {};  // ASCII: assimp's parser is bounded by the file
    throw core::InputError(path, "",
                           "file has " + std::to_string(bytes.size()) +
                               " bytes; expected an ASCII STL starting with 'solid' or a binary "
                               "STL of at least 84 bytes");
  }
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, sizeof count);
  const std::uint64_t binarySize = std::uint64_t(count) * 50 + 84;
  const bool assimpSeesBinary = static_cast<std::uint32_t>(binarySize) == bytes.size();
  if (binarySize == bytes.size()) return {3 * std::uint64_t(count), count};
  if (startsWithSolid(bytes) && !assimpSeesBinary) return {};  // ASCII
  throw core::InputError(path, "byte 80",
                         "binary STL declares " + std::to_string(count) + " triangles, " +
                             std::to_string(binarySize) + " bytes; expected 84 + 50 x count = " +
                             "the file's " + std::to_string(bytes.size()) + " bytes");
}

bool finite(const aiVector3D& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Post-processing indexes vertex arrays with the face indices unchecked: refuse what
// would make it read out of bounds, before it runs.
void validate(const aiScene& s, const std::string& path) {
  for (unsigned mi = 0; mi < s.mNumMeshes; ++mi) {
    const aiMesh* am = s.mMeshes[mi];
    const std::string mesh = s.mNumMeshes > 1 ? "mesh " + std::to_string(mi) + ", " : "";
    if (am == nullptr || (am->mNumVertices > 0 && am->mVertices == nullptr) ||
        (am->mNumFaces > 0 && am->mFaces == nullptr))
      throw core::InputError(path, "mesh " + std::to_string(mi), "expected vertex and face arrays");
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      if (!finite(am->mVertices[v]))
        throw core::InputError(path, mesh + "vertex " + std::to_string(v),
                               "expected a finite position");
      if (am->HasVertexColors(0)) {
        const aiColor4D& c = am->mColors[0][v];
        if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b) ||
            !std::isfinite(c.a))
          throw core::InputError(path, mesh + "vertex " + std::to_string(v),
                                 "expected a finite colour");
      }
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices == 0 || face.mIndices == nullptr)
        throw core::InputError(path, mesh + "face " + std::to_string(f),
                               "expected at least one vertex index");
      for (unsigned k = 0; k < face.mNumIndices; ++k)
        if (face.mIndices[k] >= am->mNumVertices)
          throw core::InputError(path, mesh + "face " + std::to_string(f),
                                 "vertex index " + std::to_string(face.mIndices[k]) +
                                     " out of range (expected below the vertex count " +
                                     std::to_string(am->mNumVertices) + ")");
    }
  }
}

}  // namespace

Mesh importWithAssimp(const std::string& path) {
  const std::string bytes = readTextFile(path);
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  detail::PlyLayout ply;
  if (ext == ".ply") ply = detail::checkPlyHeader(bytes, path);
  const detail::PlyCounts counts = ext == ".stl" ? checkStlSize(bytes, path) : ply.counts;
  core::MemoryBudget::require(core::MemoryBudget::product(counts.vertices, kImportBytesPerVertex) +
                                  core::MemoryBudget::product(counts.faces, kImportBytesPerFace),
                              "importing " + std::to_string(counts.vertices) + " vertices and " +
                                  std::to_string(counts.faces) + " faces",
                              path);
  if (ext == ".ply") return detail::readPlyBody(ply, bytes, path);

  Assimp::Importer importer;
  // Points and lines are of no use to a triangle renderer.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // From memory: the bytes checked above are the bytes assimp reads.
  const aiScene* s =
      importer.ReadFileFromMemory(bytes.data(), bytes.size(), 0, ext.substr(1).c_str());
  if (s == nullptr)
    throw core::InputError(path, "", std::string("assimp: ") + importer.GetErrorString());
  validate(*s, path);
  s = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                   aiProcess_SortByPType);
  if (s == nullptr)
    throw core::InputError(path, "", std::string("assimp: ") + importer.GetErrorString());

  Mesh mesh;
  bool anyColor = false;
  for (unsigned mi = 0; mi < s->mNumMeshes; ++mi) {
    const aiMesh* am = s->mMeshes[mi];
    const bool colored = am->HasVertexColors(0);
    const auto first = static_cast<unsigned>(mesh.positions.size());
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D& p = am->mVertices[v];
      mesh.positions.emplace_back(p.x, p.y, p.z);
      if (colored) {
        const aiColor4D& c = am->mColors[0][v];
        mesh.colors.resize(mesh.positions.size(), glm::dvec3(1.0));
        mesh.colors.back() =
            glm::clamp(glm::dvec3(c.r, c.g, c.b), glm::dvec3(0.0), glm::dvec3(1.0));
        anyColor = true;
      }
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;
      // Post-processing keeps indices in range; checked again as it costs nothing.
      if (std::max({face.mIndices[0], face.mIndices[1], face.mIndices[2]}) >= am->mNumVertices)
        throw core::InputError(path, "face " + std::to_string(f), "vertex index out of range");
      mesh.triangles.emplace_back(first + face.mIndices[0], first + face.mIndices[1],
                                  first + face.mIndices[2]);
    }
  }
  // STL stores three vertices per facet with the facet normal, so assimp's join keeps
  // them apart; merging exact positions restores the shared vertices (and smooth
  // normals). A coloured mesh is left as it is: a coloured seam must keep both colours.
  if (!anyColor) mergeIdenticalPositions(mesh);
  for (const glm::dvec3& p : mesh.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw core::InputError(path, "", "expected finite vertex positions");
  if (anyColor) mesh.colors.resize(mesh.positions.size(), glm::dvec3(1.0));
  return mesh;
}

}  // namespace phongdiff::scene
