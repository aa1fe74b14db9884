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

}  // namespace phongdiff::app
