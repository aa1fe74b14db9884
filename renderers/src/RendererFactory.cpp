#include "phongdiff/renderers/RendererFactory.hpp"

#include "GlBackendWord.hpp"
#include "phongdiff/gl_reference/GlMemoryNeed.hpp"
#include "phongdiff/gl_reference/GlRenderer.hpp"
#include "phongdiff/software/MemoryNeed.hpp"
#include "phongdiff/software/SoftwareRenderer.hpp"

namespace phongdiff::renderers {

using scene::RendererKind;
using software::Precision;

std::unique_ptr<scene::Renderer> makeRenderer(RendererKind kind, const std::string& backend,
                                              gl_reference::GlOptions gl) {
  switch (kind) {
    case RendererKind::Software:
      return std::make_unique<software::SoftwareRenderer>(Precision::Float);
    case RendererKind::Oracle:
      return std::make_unique<software::SoftwareRenderer>(Precision::Double);
    case RendererKind::Gl:
      gl.backend = glBackendOf(backend);
      return std::make_unique<gl_reference::GlRenderer>(gl);
  }
  throw std::logic_error("renderers::makeRenderer: unknown renderer kind");
}

std::uint64_t rendererMemoryNeed(RendererKind kind, const scene::Scene& scene) {
  switch (kind) {
    case RendererKind::Software:
      return software::memoryNeed(scene, Precision::Float);
    case RendererKind::Oracle:
      return software::memoryNeed(scene, Precision::Double);
    case RendererKind::Gl:
      return gl_reference::glMemoryNeed(scene);
  }
  throw std::logic_error("renderers::rendererMemoryNeed: unknown renderer kind");
}

bool isGlBackend(const std::string& word) {
  return word == "llvmpipe" || word == "softpipe";
}

}  // namespace phongdiff::renderers
