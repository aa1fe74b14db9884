#pragma once
// One bench row in a process of its own, forked after its scene is loaded: the row's
// peak resident memory is then that of a process that loaded the scene and rendered it
// (with this program's libraries), not a mix of every row before it; GL gets its own
// gallium screen (the driver and LP_NUM_THREADS are read once per OSMesa process or EGL
// display).
#include <functional>
#include <memory>
#include <string>

#include "phongdiff/perf/BenchMatrix.hpp"
#include "phongdiff/perf/RowResult.hpp"
#include "phongdiff/scene/Renderer.hpp"

namespace phongdiff::perf {

// The app's renderers: software, oracle, or gl on llvmpipe/softpipe, on the bench's GL
// platform ("") or on RowSpec::platform.
using RendererFactory = std::function<std::unique_ptr<scene::Renderer>(
    const std::string& renderer, const std::string& backend, const std::string& platform)>;

struct RowContext {
  RendererFactory factory;
  int frames = 10;
  int warmup = 1;
  double rowSeconds = 20.0;
  // Raw image files (RawImageFile.hpp) of the case's references: the oracle row and the
  // llvmpipe row write theirs; every row compares with those that exist.
  std::string oracleImage, llvmpipeImage;
  std::string timerImage;     // where the GL frame timer writes its last frame
  std::string timerPlatform;  // its --platform ("": its own default)
};

RowResult runRowProcess(const scene::Scene& scene, const RowSpec& row, const RowContext& ctx);

}  // namespace phongdiff::perf
