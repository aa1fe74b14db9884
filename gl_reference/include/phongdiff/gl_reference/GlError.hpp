#pragma once
// The GL reference cannot run here (exit 3): no OSMesa, a context or driver that fails,
// a driver limit (uniform block size, framebuffer size, memory), shaders this driver does
// not compile. Not for misuse by a caller (render before prepare, a scene the loader
// would refuse): that is std::logic_error (exit 4), as in the software renderer.
#include <string>

#include "phongdiff/core/RendererUnavailable.hpp"

namespace phongdiff::gl_reference {

class GlError : public core::RendererUnavailable {
 public:
  explicit GlError(const std::string& reason)
      : core::RendererUnavailable("GL reference unavailable: " + reason) {}
};

}  // namespace phongdiff::gl_reference
