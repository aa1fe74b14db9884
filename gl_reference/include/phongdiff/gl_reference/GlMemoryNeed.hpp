#pragma once
// Upper bound of the memory one GL reference render of `scene` holds at its peak: the
// context (OSMesa or EGL) and driver, the FBO (RGBA32F, R32I ids, DEPTH32F), the readback,
// the returned image and the uploaded meshes (the loaded scene excluded). Measured peak
// resident sizes with a margin; the resource tests check them (docs/reliability.md).
#include <cstdint>

#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::gl_reference {

std::uint64_t glMemoryNeed(const scene::Scene& scene);

}  // namespace phongdiff::gl_reference
