#pragma once
// The bounding sphere that near/far are fitted to (docs/scene.md): centre of the
// axis-aligned box of all vertices, radius the largest distance from it to a vertex.
#include <glm/glm.hpp>

#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::scene {

struct BoundingSphere {
  glm::dvec3 centre{0.0};
  double radius = 0.0;
};

// Over every vertex of every object; an empty scene gives centre 0, radius 0.
BoundingSphere boundingSphere(const Scene& scene);

}  // namespace phongdiff::scene
