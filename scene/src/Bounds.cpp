#include "phongdiff/scene/Bounds.hpp"

#include <algorithm>
#include <limits>

namespace phongdiff::scene {

BoundingSphere boundingSphere(const Scene& scene) {
  glm::dvec3 lo(std::numeric_limits<double>::infinity());
  glm::dvec3 hi(-std::numeric_limits<double>::infinity());
  for (const Object& o : scene.objects) {
    for (const glm::dvec3& p : o.mesh.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  }
  BoundingSphere s;
  if (lo.x > hi.x) return s;
  s.centre = 0.5 * (lo + hi);
  for (const Object& o : scene.objects)
    for (const glm::dvec3& p : o.mesh.positions)
      s.radius = std::max(s.radius, glm::length(p - s.centre));
  return s;
}

}  // namespace phongdiff::scene
