#pragma once
#include <memory>
#include <string>

#include "phongdiff/scene/Renderer.hpp"

namespace phongdiff::app {

// "software", "oracle" or "gl" (on backend "llvmpipe" or "softpipe").
std::unique_ptr<scene::Renderer> makeRenderer(const std::string& name, const std::string& backend);

}  // namespace phongdiff::app
