#include "AssimpChecks.hpp"

#include <assimp/scene.h>

#include <cmath>

#include "phongdiff/core/InputError.hpp"

namespace phongdiff::scene::detail {

namespace {

bool finite(const aiVector3D& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

void validateAssimpScene(const aiScene& s, const std::string& path) {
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

}  // namespace phongdiff::scene::detail
