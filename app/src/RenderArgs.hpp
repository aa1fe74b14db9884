#pragma once
// What to render and how: the arguments of render, and of the renders that compare
// --scene, check, accuracy, diagnose and explain make (docs/cli.md).
#include <optional>
#include <string>
#include <utility>

#include "phongdiff/gl_reference/GlOptions.hpp"
#include "phongdiff/scene/Framing.hpp"
#include "phongdiff/scene/RenderOptions.hpp"
#include "phongdiff/scene/RendererKind.hpp"
#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::app {

struct RenderArgs {
  std::string scene;  // path, or empty for the built-in default scene
  scene::RendererKind renderer = scene::RendererKind::Software;
  std::string backend = "llvmpipe";  // GL driver: llvmpipe | softpipe
  gl_reference::GlOptions gl;        // --gl-platform, --gl-device (its backend: `backend`)
  scene::RenderOptions options;
  std::optional<std::pair<int, int>> size;  // --size, overriding the scene's
  scene::View view = scene::View::Auto;     // --view: for a scene without a camera
  std::string sceneOut;                     // --scene-out: the scene built around a model
  int repeat = 0;                           // --repeat: timed frames after a warm-up
  std::string output;
};

// The scene of `args` (the built-in default scene for ""; a scene file or a model file,
// docs/scene.md), at --size when given. A scene without a camera is framed from --view
// for `frameSize` when given (the size of the image it is compared with), else for
// --size. With --scene-out, writes the scene built around a model file there
// (InputError for anything else).
scene::Scene loadFor(const RenderArgs& args,
                     std::optional<std::pair<int, int>> frameSize = std::nullopt);

// How messages and JSON name the scene of `args`: its path, or "default".
std::string sceneWord(const RenderArgs& args);

}  // namespace phongdiff::app
