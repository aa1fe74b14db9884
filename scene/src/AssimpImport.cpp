// Binary STL through assimp: it is not worth a reader of our own, and it has no line
// numbers to report anyway (ASCII STL is ours: StlReader.cpp). PLY went through assimp too
// until fuzzing found its reader corrupting the heap on some files; it is ours now
// (PlyReader.cpp) and only shares the memory budget here. Assimp believes what a file says
// (header counts, face indices), so the file is checked before assimp reads it and what
// assimp returns is checked before its post-processing runs on it.
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <optional>

#include "AssimpChecks.hpp"
#include "PlyHeader.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/scene/MeshImport.hpp"
#include "phongdiff/scene/PolygonTriangulator.hpp"
#include "phongdiff/scene/TextEncoding.hpp"

namespace phongdiff::scene {

namespace {

// What assimp and we hold per vertex and per face while importing, rounded up: assimp's
// vertex, normal and colour (40 bytes) and its PLY element instance (~100), our position,
// colour, normal (72) and merge map entry (~64); assimp's face (16 + 12 of indices, ~8 of
// PLY list), our triangle (12).
constexpr std::uint64_t kImportBytesPerVertex = 288;
constexpr std::uint64_t kImportBytesPerFace = 64;

bool startsWithSolid(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  return first != std::string::npos && text.compare(first, 5, "solid") == 0;
}

// An STL file is binary or ASCII: `counts` of a binary one, or the `text` of an ASCII one.
struct StlInput {
  std::optional<detail::PlyCounts> counts;
  std::string text;
};

// Binary STL: an 80-byte header, a 32-bit triangle count, 50 bytes per triangle; known by
// its size, as assimp knows it (so an 80-byte header may start with anything). Assimp
// takes a file as binary when count * 50 + 84 equals its size in 32-bit arithmetic, so a
// count that wraps around would make it allocate gigabytes for an 88-byte file. Anything
// else must be text (in any encoding) starting with "solid".
StlInput classifyStl(const std::string& bytes, const std::string& path) {
  std::uint32_t count = 0;
  if (bytes.size() >= 84) std::memcpy(&count, bytes.data() + 80, sizeof count);
  const std::uint64_t binarySize = std::uint64_t(count) * 50 + 84;
  if (bytes.size() >= 84 && binarySize == bytes.size())
    return {detail::PlyCounts{3 * std::uint64_t(count), count}, ""};
  std::string text = decodeText(bytes, path);
  const bool assimpSeesBinary =
      bytes.size() >= 84 && static_cast<std::uint32_t>(binarySize) == bytes.size();
  if (startsWithSolid(text) && !assimpSeesBinary) return {std::nullopt, std::move(text)};
  if (bytes.size() < 84)
    throw core::InputError(path, "",
                           "file has " + std::to_string(bytes.size()) +
                               " bytes; expected an ASCII STL starting with 'solid' or a binary "
                               "STL of at least 84 bytes");
  throw core::InputError(path, "byte 80",
                         "binary STL declares " + std::to_string(count) + " triangles, " +
                             std::to_string(binarySize) + " bytes; expected 84 + 50 x count = " +
                             "the file's " + std::to_string(bytes.size()) + " bytes");
}

}  // namespace

Mesh importWithAssimp(const std::string& path, ImportSummary& summary) {
  std::string bytes = readTextFile(path);
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  detail::PlyCounts counts;
  detail::PlyLayout ply;
  if (ext == ".ply") {
    // A binary PLY starts with "ply": only an ASCII one can have a byte-order mark.
    bytes = decodeText(std::move(bytes), path);
    ply = detail::checkPlyHeader(bytes, path);
    counts = ply.counts;
  } else {
    const StlInput stl = classifyStl(bytes, path);
    if (!stl.counts) return parseAsciiStl(stl.text, path, summary);
    counts = *stl.counts;
  }
  core::MemoryBudget::require(core::MemoryBudget::product(counts.vertices, kImportBytesPerVertex) +
                                  core::MemoryBudget::product(counts.faces, kImportBytesPerFace),
                              "importing " + std::to_string(counts.vertices) + " vertices and " +
                                  std::to_string(counts.faces) + " faces",
                              path);
  if (ext == ".ply") return detail::readPlyBody(ply, bytes, path, summary);

  Assimp::Importer importer;
  // Points and lines are of no use to a triangle renderer.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // From memory: the bytes checked above are the bytes assimp reads.
  const aiScene* s =
      importer.ReadFileFromMemory(bytes.data(), bytes.size(), 0, ext.substr(1).c_str());
  if (s == nullptr)
    throw core::InputError(path, "", std::string("assimp: ") + importer.GetErrorString());
  detail::validateAssimpScene(*s, path);
  s = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                   aiProcess_SortByPType);
  if (s == nullptr)
    throw core::InputError(path, "", std::string("assimp: ") + importer.GetErrorString());

  Mesh mesh;
  bool anyColor = false;
  PolygonTriangulator triangulator;  // for its checks: binary STL has only triangles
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
      const unsigned corners[3] = {first + face.mIndices[0], first + face.mIndices[1],
                                   first + face.mIndices[2]};
      triangulator.triangulate(mesh.positions, corners, mesh.triangles, summary);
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
