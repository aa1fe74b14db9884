#pragma once
// How this library gets a renderer without depending on the renderers.
#include <functional>
#include <memory>
#include <string>

#include "phongdiff/scene/Renderer.hpp"
#include "phongdiff/scene/RendererKind.hpp"

namespace phongdiff::report {

// Makes a renderer by kind and GL backend (renderers::makeRenderer, from the app).
using RendererMaker = std::function<std::unique_ptr<scene::Renderer>(scene::RendererKind kind,
                                                                     const std::string& backend)>;

}  // namespace phongdiff::report
