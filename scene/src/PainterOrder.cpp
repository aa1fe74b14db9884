#include "phongdiff/scene/PainterOrder.hpp"

#include <algorithm>

namespace phongdiff::scene {

std::vector<TriangleRef> painterOrder(const Scene& scene) {
  const glm::dmat4 view = scene.camera.view();
  std::vector<TriangleRef> order;
  std::vector<double> depth;  // mean camera-space z; more negative is farther
  for (std::uint32_t o = 0; o < scene.objects.size(); ++o) {
    const Mesh& m = scene.objects[o].mesh;
    for (std::uint32_t t = 0; t < m.triangles.size(); ++t) {
      double z = 0.0;
      for (int k = 0; k < 3; ++k) z += (view * glm::dvec4(m.positions[m.triangles[t][k]], 1.0)).z;
      order.push_back({o, t});
      depth.push_back(z / 3.0);
    }
  }
  std::vector<std::uint32_t> idx(order.size());
  for (std::uint32_t i = 0; i < idx.size(); ++i) idx[i] = i;
  // Stable, so that equal depths keep scene order and every renderer agrees.
  std::stable_sort(idx.begin(), idx.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return depth[a] < depth[b]; });
  std::vector<TriangleRef> sorted(order.size());
  for (std::size_t i = 0; i < idx.size(); ++i) sorted[i] = order[idx[i]];
  return sorted;
}

}  // namespace phongdiff::scene
