#include "phongdiff/renderers/PixelExplain.hpp"

#include <algorithm>

#include "GlBackendWord.hpp"
#include "phongdiff/gl_reference/GlRenderer.hpp"
#include "phongdiff/renderers/RendererFactory.hpp"
#include "phongdiff/software/SoftwareRenderer.hpp"

namespace phongdiff::renderers {

PixelExplanations explainPixel(const scene::Scene& scene, const scene::RenderOptions& options,
                               const std::string& backend, const gl_reference::GlOptions& gl, int x,
                               int y) {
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
