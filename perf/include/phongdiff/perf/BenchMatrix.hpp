#pragma once
// The run matrix of `phongdiff bench`: cases (scene x shading, plus the scaling sweeps),
// each with its rows (renderer and options). The oracle and GL llvmpipe come first in a
// case: every later row is compared with their images.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "phongdiff/perf/BenchOptions.hpp"
#include "phongdiff/scene/RenderOptions.hpp"
#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::perf {

struct RowSpec {
  std::string renderer;              // software | oracle | gl | gl_frame_timer
  std::string backend = "llvmpipe";  // of gl and gl_frame_timer
  // gl: "" the bench's GL platform (BenchOptions::glPlatform), or "egl" for the row on EGL
  // beside OSMesa (docs/performance.md).
  std::string platform;
  scene::RenderOptions options;  // threads resolved (> 0)
  // "software 2t", "software 1t", "software 2t precise", "software 2t painter (seed)",
  // "oracle 2t", "gl llvmpipe 2t", "gl egl llvmpipe 2t", "gl softpipe",
  // "gl_frame_timer llvmpipe 2t"
  std::string label() const;
  bool isOracle() const;
  // The gl llvmpipe row with the default options and platform: the GL reference.
  bool isLlvmpipe() const;
};

// "matrix": a scene file x shading; "triangles" / "pixels": the scaling sweeps, whose
// x is the triangle count or the pixel count.
struct BenchCase {
  std::string group;
  std::string name;       // the scene's name, or "sphere 4096 triangles" for a sweep point
  std::string sceneFile;  // "default" for the built-in scene; "" for a built sweep scene
  scene::Shading shading = scene::Shading::Phong;
  std::function<scene::Scene()> load;  // loaded just before the case runs, dropped after
  std::vector<RowSpec> rows;
};

// "phong", "gouraud" or "flat": as --shader spells them (the JSON, tables, the timer's args).
const char* shadingWord(scene::Shading s);

// Throws core::InputError for a scene file that does not load (checked up front, so that
// a typo fails before an hour of measuring).
std::vector<BenchCase> benchCases(const BenchOptions& options);

// The threads of the N-thread rows: options.threads, or the hardware threads.
int benchThreads(const BenchOptions& options);

// The uv sphere of the scaling sweep with at least `triangles` triangles (1024 * 4^k
// exactly) at width x height.
scene::Scene sweepSphere(int rings, int segments, int width, int height);

// The memory bound of issue 8: the loaded mesh + 2 x the framebuffer (core::Image, rgba
// and triangle ids) + 64 MiB.
std::uint64_t meshBytes(const scene::Scene& s);
std::uint64_t framebufferBytes(const scene::Scene& s);
std::uint64_t memoryBound(const scene::Scene& s);

}  // namespace phongdiff::perf
