#include "phongdiff/renderers/PixelExplain.hpp"

#include <algorithm>

#include "GlBackendWord.hpp"
#include "phongdiff/gl_reference/GlRenderer.hpp"
#include "phongdiff/renderers/RendererFactory.hpp"
#include "phongdiff/software/SoftwareRenderer.hpp"

namespace phongdiff::renderers {

std::vector<scene::RendererExplanation> explainPixel(const scene::Scene& scene,
                                                     const scene::RenderOptions& options,
                                                     const std::string& backend, int x, int y) {
  std::vector<scene::RendererExplanation> out;
  // Software first, then the oracle; GL's goes between them. Each renderer lives only for
  // its own explanation, so that one at a time holds memory.
  for (const auto precision : {software::Precision::Float, software::Precision::Double}) {
    software::SoftwareRenderer sw(precision);
    sw.prepare(scene, options);
    (void)sw.render();
    out.push_back(sw.explain(x, y));
  }
  gl_reference::GlRenderer gl(glBackendOf(backend));
  gl.prepare(scene, options);
  out.insert(out.begin() + 1, gl.explain(scene, x, y));
  return out;
}

std::uint64_t explainMemoryNeed(const scene::Scene& scene) {
  const std::uint64_t pixels = static_cast<std::uint64_t>(scene.image.width) * scene.image.height;
  return std::max({rendererMemoryNeed(scene::RendererKind::Software, scene),
                   rendererMemoryNeed(scene::RendererKind::Oracle, scene),
                   rendererMemoryNeed(scene::RendererKind::Gl, scene) + 4 * 16 * pixels});
}

}  // namespace phongdiff::renderers
