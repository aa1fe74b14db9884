#pragma once
// What `phongdiff bench` is asked to measure (docs/performance.md).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "phongdiff/scene/RenderOptions.hpp"

namespace phongdiff::perf {

struct BenchOptions {
  std::vector<std::string> scenes;  // scene files; "default": the built-in default scene
  std::vector<scene::Shading> shadings = {scene::Shading::Phong, scene::Shading::Gouraud};
  scene::Terms terms;
  std::optional<std::pair<int, int>> size;  // --size WxH for every scene of the matrix
  int frames = 10;                          // timed frames per row, after the warm-up
  int warmup = 1;
  int threads = 0;           // N of the N-thread rows and LP_NUM_THREADS; 0: hardware threads
  double rowSeconds = 20.0;  // a row stops timing after this, once it has 3 frames
  bool quick = false;        // the small matrix (CI, tests)
  bool scaling = false;      // add the triangle and pixel sweeps
  std::string glFrameTimer;  // the independent GL timing program; "": no such row
  // The GL rows' platform as resolved ("osmesa", "egl"; "": not known): the timer runs on
  // it, and with "osmesa" the full matrix adds a gl row on EGL.
  std::string glPlatform;
};

}  // namespace phongdiff::perf
