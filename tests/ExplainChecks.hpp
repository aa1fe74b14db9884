#pragma once
// Checks shared by the software and GL explain tests.
#include <algorithm>
#include <cstddef>

#include <glm/glm.hpp>

#include "phongdiff/scene/PixelExplanation.hpp"
#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::test {

// How far the explanation's barycentrics, mixing the visible triangle's vertices, land
// from its reported position, relative to the triangle's size (its largest distance from
// vertex a).
inline double barycentricPositionError(const scene::RendererExplanation& e,
                                       const scene::Mesh& mesh) {
  glm::dvec3 mix(0.0);
  double size = 0.0;
  for (int k = 0; k < 3; ++k) {
    const glm::dvec3& p = mesh.positions[e.vertices[static_cast<std::size_t>(k)]];
    mix += e.barycentrics[k] * p;
    size = std::max(size, glm::length(p - mesh.positions[e.vertices[0]]));
  }
  return glm::length(mix - e.position) / size;
}

}  // namespace phongdiff::test
