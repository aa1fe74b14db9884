#pragma once
// A render of a scene with its frame times (--repeat) and the renderer's description,
// for render and check.
#include <string>
#include <utility>
#include <vector>

#include "FrameTimer.hpp"
#include "RenderArgs.hpp"
#include "phongdiff/core/Image.hpp"
#include "phongdiff/scene/Renderer.hpp"

namespace phongdiff::app {

struct TimedRender {
  core::Image image;
  FrameTimes times;
  std::string description;
  std::vector<std::pair<std::string, std::string>> provenance;  // GL: its platform and device
};

// Prepares `renderer` for `scene` with `args.options` and times args.repeat frames.
TimedRender renderTimed(scene::Renderer& renderer, const scene::Scene& scene,
                        const RenderArgs& args);

// The same with a renderer of `kind` that lives only as long as this call, so that its
// buffers are freed before the next renderer starts.
TimedRender renderWith(scene::RendererKind kind, const scene::Scene& scene, const RenderArgs& args);

}  // namespace phongdiff::app
