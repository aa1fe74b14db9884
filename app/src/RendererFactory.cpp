#include "RendererFactory.hpp"

#include "phongdiff/gl_reference/GlMemoryNeed.hpp"
#include "phongdiff/gl_reference/GlRenderer.hpp"
#include "phongdiff/scene/InputError.hpp"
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
  throw scene::InputError("--renderer: expected software, gl or oracle, got '" + name + "'");
}

std::uint64_t rendererMemoryNeed(const std::string& name, const scene::Scene& scene) {
  if (name == "gl") return gl_reference::glMemoryNeed(scene);
  return software::memoryNeed(
      scene, name == "oracle" ? software::Precision::Double : software::Precision::Float);
}

}  // namespace phongdiff::app
