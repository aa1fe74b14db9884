#include "phongdiff/scene/VertexNormals.hpp"

#include <cmath>

namespace phongdiff::scene {

glm::dvec3 faceNormal(const Mesh& mesh, std::size_t t) {
  const glm::uvec3 f = mesh.triangles[t];
  const glm::dvec3 a = mesh.positions[f.x];
  return glm::cross(mesh.positions[f.y] - a, mesh.positions[f.z] - a);
}

void computeVertexNormals(Mesh& mesh) {
  const std::size_t nv = mesh.positions.size();
  std::vector<glm::dvec3> sum(nv, glm::dvec3(0.0));
  std::vector<double> magnitude(nv, 0.0);  // sum of |face normal|, the scale of "near zero"
  std::vector<glm::dvec3> largest(nv, glm::dvec3(0.0));  // largest incident face normal
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const glm::dvec3 n = faceNormal(mesh, t);
    const double len = glm::length(n);
    for (int k = 0; k < 3; ++k) {
      const unsigned v = mesh.triangles[t][k];
      sum[v] += n;
      magnitude[v] += len;
      if (len > glm::length(largest[v])) largest[v] = n;
    }
  }
  mesh.normals.assign(nv, glm::dvec3(0.0));
  for (std::size_t v = 0; v < nv; ++v) {
    const double len = glm::length(sum[v]);
    // Cancelling faces leave a sum that is rounding noise relative to the faces themselves.
    if (len > 1e-12 * magnitude[v] && len > 0.0) {
      mesh.normals[v] = sum[v] / len;
    } else if (glm::length(largest[v]) > 0.0) {
      mesh.normals[v] = glm::normalize(largest[v]);
    }
  }
}

}  // namespace phongdiff::scene
