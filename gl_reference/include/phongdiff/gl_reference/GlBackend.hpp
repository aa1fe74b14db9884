#pragma once
// Which of Mesa's gallium software drivers OSMesa or EGL's software device runs. Mesa
// chooses it once per OSMesa process and once per EGL display (docs/gl_reference.md).
#include <string>

namespace phongdiff::gl_reference {

enum class GlBackend { Llvmpipe, Softpipe };

// "llvmpipe" / "softpipe": the GALLIUM_DRIVER value and the prefix of GL_RENDERER.
std::string backendName(GlBackend backend);

}  // namespace phongdiff::gl_reference
