#pragma once
// Measurements of the driver on our own FBO, so that the software rasterizer can
// match them and docs/gl_reference.md can state them: which pixels a triangle
// covers, and what a GLSL expression evaluates to.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "phongdiff/gl_reference/GlBackend.hpp"
#include "phongdiff/gl_reference/GlError.hpp"
#include "phongdiff/gl_reference/GlOptions.hpp"

namespace phongdiff::gl_reference {

class GlContext;

class GlProbe final {
 public:
  explicit GlProbe(const GlOptions& options = {});
  explicit GlProbe(GlBackend backend);  // glOptionsWith(backend)
  ~GlProbe();
  GlProbe(const GlProbe&) = delete;
  GlProbe& operator=(const GlProbe&) = delete;

  // Pixels covered by one triangle given in GL window coordinates (y up; pixel
  // (x, y) has its centre at (x + 0.5, y + 0.5)) on a width x height FBO.
  // Result [y * width + x], y = 0 the bottom row, as GL counts.
  std::vector<bool> coverage(int width, int height, const std::array<glm::dvec2, 3>& window);

  // A GLSL vec4 expression evaluated in one fragment, with the functions of
  // phong_model.glsl in scope and `uIn` (vec4 uniform) = in.
  glm::vec4 evaluate(const std::string& expression, glm::vec4 in);

  // The same for many inputs in one draw: fragment i of a w x h target reads its
  // input bit for bit from an RGBA32F texture as `probeIn` (a vec4). Result i is
  // the expression at input i; each input is independent of the others. `functions`
  // (GLSL, built-ins only) is compiled before the model, for candidate rewrites.
  std::vector<glm::vec4> evaluateMany(const std::string& expression,
                                      const std::vector<glm::vec4>& inputs,
                                      const std::string& functions = "");

  std::string glRenderer() const;

 private:
  std::unique_ptr<GlContext> context_;
};

}  // namespace phongdiff::gl_reference
