#include "MeshTopology.hpp"

#include <algorithm>

namespace phongdiff::scene::test {

std::map<std::pair<unsigned, unsigned>, int> edgeUse(const Mesh& mesh) {
  std::map<std::pair<unsigned, unsigned>, int> use;
  for (const glm::uvec3& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const unsigned a = t[k], b = t[(k + 1) % 3];
      ++use[{std::min(a, b), std::max(a, b)}];
    }
  return use;
}

bool isClosedAndConsistent(const Mesh& mesh) {
  std::map<std::pair<unsigned, unsigned>, int> directed;
  for (const glm::uvec3& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    if (count != 1) return false;
    const auto back = directed.find({edge.second, edge.first});
    if (back == directed.end() || back->second != 1) return false;
  }
  return !directed.empty();
}

}  // namespace phongdiff::scene::test
