#pragma once
// The GL reference cannot run here: a failure of the GL context or driver (not of the
// user's input), including a scene that exceeds a limit of the GLSL reference such as the
// number of lights. Misuse of the renderer is a std::logic_error, as everywhere.
#include <string>

#include "phongdiff/core/RendererUnavailable.hpp"

namespace phongdiff::gl_reference {

class GlError : public core::RendererUnavailable {
 public:
  explicit GlError(const std::string& reason)
      : core::RendererUnavailable("GL reference unavailable: " + reason) {}
};

}  // namespace phongdiff::gl_reference
