#pragma once
// The one interface the app and the benchmarks drive every renderer through.
// prepare() does the per-scene work (conversion, upload); render() is one frame
// and is what --repeat times. The scene given to prepare() must outlive the frames
// rendered from it: a renderer may read its meshes rather than copy them.
#include <string>
#include <utility>
#include <vector>

#include "phongdiff/core/Image.hpp"
#include "phongdiff/scene/RenderOptions.hpp"
#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::scene {

class Renderer {
 public:
  virtual ~Renderer() = default;
  virtual void prepare(const Scene& scene, const RenderOptions& options) = 0;
  virtual core::Image render() = 0;
  // One frame into `out`, reusing its storage when it already has the frame's size (the
  // frame loops of bench and --repeat): the same pixels as render().
  virtual void renderInto(core::Image& out) { out = render(); }
  // e.g. "software float" or "llvmpipe (LLVM 15.0.6, 256 bits) / 4.5 (Core Profile) Mesa 22.3.6"
  virtual std::string description() const = 0;
  // What made the image beyond description(), as keys the JSON outputs add: the GL
  // reference's platform, device and driver strings (docs/metrics.md); none for software.
  virtual std::vector<std::pair<std::string, std::string>> provenance() const { return {}; }
};

}  // namespace phongdiff::scene
