#pragma once
// Upper bound of the memory one software render of `scene` holds at its peak (the
// renderer's buffers, its copy of the geometry and the returned image; the loaded
// scene excluded), so that a run is refused before it starts rather than killed midway.
// The coefficients are measured peak resident sizes with a margin; the resource tests
// check them against the real peak (docs/reliability.md).
#include <cstdint>

#include "phongdiff/scene/Scene.hpp"
#include "phongdiff/software/SoftwareRenderer.hpp"

namespace phongdiff::software {

std::uint64_t memoryNeed(const scene::Scene& scene, Precision precision);

}  // namespace phongdiff::software
