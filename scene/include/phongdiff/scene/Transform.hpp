#pragma once
// An object's placement in the scene file ("transform"), baked into world-space
// positions by the loader: p' = translate + Rz * Ry * Rx * (scale * p), i.e. scaled,
// then rotated about X, then Y, then Z (degrees, right-handed), then translated.
#include <glm/glm.hpp>

#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::scene {

struct Transform {
  glm::dvec3 scale{1.0};      // per axis, > 0 (a mirror would turn the winding inside out)
  glm::dvec3 rotateDeg{0.0};  // about X, then Y, then Z
  glm::dvec3 translate{0.0};

  glm::dmat4 matrix() const;
};

// Transforms the positions; normals are not touched (the loader computes them afterwards).
void applyTransform(Mesh& mesh, const Transform& transform);

}  // namespace phongdiff::scene
