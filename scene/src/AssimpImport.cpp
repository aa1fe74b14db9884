// PLY and STL through assimp: their binary variants are not worth a reader of our
// own, and neither format has line numbers to report anyway.
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <tuple>

#include "phongdiff/scene/InputError.hpp"
#include "phongdiff/scene/MeshImport.hpp"

namespace phongdiff::scene {

namespace {

// Assimp 5.2 loops forever on a PLY whose header never ends, so check that much first.
void checkPlyHeader(const std::string& path) {
  std::string head = readTextFile(path).substr(0, 1 << 16);
  if (head.rfind("ply", 0) != 0) throw InputError(path, "line 1", "expected the PLY magic 'ply'");
  if (head.find("\nend_header") == std::string::npos)
    throw InputError(path, "", "expected a PLY header closed by 'end_header'");
}

}  // namespace

Mesh importWithAssimp(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path, "", "cannot read: no such file");
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".ply") checkPlyHeader(path);
  Assimp::Importer importer;
  // Points and lines are of no use to a triangle renderer.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* s = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (s == nullptr) throw InputError(path, "", std::string("assimp: ") + importer.GetErrorString());

  Mesh mesh;
  bool anyColor = false;
  // STL stores three vertices per facet with the facet normal, so assimp's join keeps
  // them apart; merging exact positions here restores the shared vertices (and smooth normals).
  std::map<std::tuple<double, double, double>, unsigned> byPosition;
  for (unsigned mi = 0; mi < s->mNumMeshes; ++mi) {
    const aiMesh* am = s->mMeshes[mi];
    const bool colored = am->HasVertexColors(0);
    std::vector<unsigned> remap(am->mNumVertices);
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D& p = am->mVertices[v];
      const glm::dvec3 pos(p.x, p.y, p.z);
      glm::dvec3 color(1.0);
      if (colored) {
        const aiColor4D& c = am->mColors[0][v];
        color = glm::clamp(glm::dvec3(c.r, c.g, c.b), glm::dvec3(0.0), glm::dvec3(1.0));
      }
      // Only uncoloured vertices are merged: a coloured seam must keep both colours.
      if (!colored) {
        const auto [it, inserted] = byPosition.try_emplace(
            {pos.x, pos.y, pos.z}, static_cast<unsigned>(mesh.positions.size()));
        remap[v] = it->second;
        if (!inserted) continue;
      } else {
        remap[v] = static_cast<unsigned>(mesh.positions.size());
      }
      mesh.positions.push_back(pos);
      if (colored) {
        mesh.colors.resize(mesh.positions.size(), glm::dvec3(1.0));
        mesh.colors.back() = color;
        anyColor = true;
      }
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.triangles.emplace_back(remap[face.mIndices[0]], remap[face.mIndices[1]],
                                  remap[face.mIndices[2]]);
    }
  }
  for (const glm::dvec3& p : mesh.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InputError(path, "", "expected finite vertex positions");
  if (anyColor) mesh.colors.resize(mesh.positions.size(), glm::dvec3(1.0));
  return mesh;
}

}  // namespace phongdiff::scene
