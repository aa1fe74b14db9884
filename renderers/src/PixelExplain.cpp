#include "phongdiff/renderers/PixelExplain.hpp"

#include <algorithm>

#include "GlBackendWord.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/core/OptionError.hpp"
#include "phongdiff/core/TextFormat.hpp"
#include "phongdiff/gl_reference/GlRenderer.hpp"
#include "phongdiff/renderers/RendererFactory.hpp"
#include "phongdiff/software/SoftwareRenderer.hpp"

namespace phongdiff::renderers {

PixelExplanations explainPixel(const scene::Scene& scene, const scene::RenderOptions& options,
                               const std::string& backend, const gl_reference::GlOptions& gl, int x,
                               int y) {
  const int w = scene.image.width;
  const int h = scene.image.height;
  if (x < 0 || y < 0 || x >= w || y >= h)
    throw core::OptionError("pixel",
                            core::formatText("(%d, %d): outside the %s image (x in 0..%d, "
                                             "y in 0..%d, row 0 at the top)",
                                             x, y, core::sizeText(w, h).c_str(), w - 1, h - 1));
  core::MemoryBudget::require(explainMemoryNeed(scene),
                              "explaining a pixel of a " + core::sizeText(w, h) + " render of " +
                                  std::to_string(scene.triangleCount()) + " triangles");
  PixelExplanations all;
  std::vector<scene::RendererExplanation>& out = all.renderers;
  // Software first, then the oracle; GL's goes between them. Each renderer lives only for
  // its own explanation, so that one at a time holds memory.
  for (const auto precision : {software::Precision::Float, software::Precision::Double}) {
    software::SoftwareRenderer sw(precision);
    sw.prepare(scene, options);
    (void)sw.render();
    out.push_back(sw.explain(x, y));
  }
  gl_reference::GlOptions where = gl;
  where.backend = glBackendOf(backend);
  gl_reference::GlRenderer glRenderer(where);
  glRenderer.prepare(scene, options);
  out.insert(out.begin() + 1, glRenderer.explain(scene, x, y));
  all.glDescription = glRenderer.description();
  all.glProvenance = glRenderer.provenance();
  return all;
}

std::uint64_t explainMemoryNeed(const scene::Scene& scene) {
  const std::uint64_t pixels = static_cast<std::uint64_t>(scene.image.width) * scene.image.height;
  return std::max({rendererMemoryNeed(scene::RendererKind::Software, scene),
                   rendererMemoryNeed(scene::RendererKind::Oracle, scene),
                   rendererMemoryNeed(scene::RendererKind::Gl, scene) + 4 * 16 * pixels});
}

}  // namespace phongdiff::renderers
