#include "RendererFactory.hpp"

#include <algorithm>

#include "phongdiff/compare/ComparisonMemory.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/core/TextFormat.hpp"
#include "phongdiff/gl_reference/GlMemoryNeed.hpp"
#include "phongdiff/gl_reference/GlRenderer.hpp"
#include "phongdiff/software/MemoryNeed.hpp"
#include "phongdiff/software/SoftwareRenderer.hpp"

namespace phongdiff::app {

std::unique_ptr<scene::Renderer> makeRenderer(const std::string& name, const std::string& backend) {
  using software::Precision;
  if (name == "software") return std::make_unique<software::SoftwareRenderer>(Precision::Float);
  if (name == "oracle") return std::make_unique<software::SoftwareRenderer>(Precision::Double);
  if (name == "gl") {
    const auto b = backend == "softpipe" ? gl_reference::GlBackend::Softpipe
                                         : gl_reference::GlBackend::Llvmpipe;
    return std::make_unique<gl_reference::GlRenderer>(b);
  }
  throw core::InputError("--renderer: expected software, gl or oracle, got '" + name + "'");
}

std::uint64_t rendererMemoryNeed(const std::string& name, const scene::Scene& scene) {
  if (name == "gl") return gl_reference::glMemoryNeed(scene);
  return software::memoryNeed(
      scene, name == "oracle" ? software::Precision::Double : software::Precision::Float);
}

void requireThreeRendererRun(const scene::Scene& scene, const std::string& what,
                             bool renderersKept) {
  const std::uint64_t sw = rendererMemoryNeed("software", scene);
  const std::uint64_t gl = rendererMemoryNeed("gl", scene);
  const std::uint64_t oracle = rendererMemoryNeed("oracle", scene);
  const std::uint64_t renderers = renderersKept ? sw + gl + oracle : std::max({sw, gl, oracle});
  const int w = scene.image.width, h = scene.image.height;
  core::MemoryBudget::require(renderers + 3 * compare::imageNeed(w, h) +
                                  compare::comparisonNeed(w, h) + compare::imageWriteNeed(w, h),
                              "a " + core::sizeText(w, h) + " " + what + " of " +
                                  std::to_string(scene.triangleCount()) +
                                  " triangles (three renders, their comparison and outputs)");
}

}  // namespace phongdiff::app
