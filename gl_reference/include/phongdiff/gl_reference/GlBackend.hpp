#pragma once
// Which gallium driver OSMesa runs on. Mesa chooses it once per process (see
// docs/gl_reference.md), so one process can only ever use one of them.
#include <string>

namespace phongdiff::gl_reference {

enum class GlBackend { Llvmpipe, Softpipe };

// "llvmpipe" / "softpipe": the GALLIUM_DRIVER value and the prefix of GL_RENDERER.
std::string backendName(GlBackend backend);

}  // namespace phongdiff::gl_reference
