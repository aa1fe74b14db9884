#pragma once
// A failure of the GL context or driver (not of the user's input), including a
// scene that exceeds a limit of the GLSL reference such as the number of lights.
#include <stdexcept>

namespace phongdiff::gl_reference {

class GlError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace phongdiff::gl_reference
