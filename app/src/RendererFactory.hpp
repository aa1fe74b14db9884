#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "phongdiff/scene/Renderer.hpp"

namespace phongdiff::app {

// "software", "oracle" or "gl" (on backend "llvmpipe" or "softpipe").
std::unique_ptr<scene::Renderer> makeRenderer(const std::string& name, const std::string& backend);

// The peak memory one render of `scene` by renderer `name` holds (scene excluded).
std::uint64_t rendererMemoryNeed(const std::string& name, const scene::Scene& scene);

// check and accuracy: refuses (InputError, exit 2) a run of software, GL and oracle on
// `scene` that needs more than --max-memory: the renderers (one at a time, or all three
// when `renderersKept`), their three images, comparisons and written outputs.
void requireThreeRendererRun(const scene::Scene& scene, const std::string& what,
                             bool renderersKept);

}  // namespace phongdiff::app
