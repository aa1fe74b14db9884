#pragma once
// The picture both softpipe tests draw (through OSMesa and through EGL): one triangle, the
// ambient term only, so every covered pixel is 0.1 * 0.2 * colour = (0.01, 0.02, 0.005).
#include <cmath>
#include <string>

#include "phongdiff/core/TextFormat.hpp"
#include "phongdiff/gl_reference/GlRenderer.hpp"
#include "support/TestScenes.hpp"

namespace phongdiff::test {

// Empty when `r` drew that colour with the triangle's id 0 at the centre (the id needs
// softpipe's pass-through geometry stage, docs/gl_reference.md), else what it drew.
inline std::string softpipeAmbientProblem(gl_reference::GlRenderer& r) {
  scene::Scene s = emptyScene(16, 16);
  addTriangles(s, {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}}, glm::dvec3(0.5, 1.0, 0.25));
  scene::RenderOptions options;
  options.terms = {true, false, false};
  r.prepare(s, options);
  const core::Image image = r.render();
  const glm::ivec2 px = pixelOf(s, {0, 0, 0});
  const float* c = at(image, px);
  const int id = triangleAt(image, px);
  const bool ok = id == 0 && std::abs(c[0] - 0.01f) < 1e-6f && std::abs(c[1] - 0.02f) < 1e-6f &&
                  std::abs(c[2] - 0.005f) < 1e-6f && c[3] == 1.0f;
  if (ok) return "";
  return core::formatText("softpipe drew %g %g %g %g id %d", c[0], c[1], c[2], c[3], id);
}

}  // namespace phongdiff::test
