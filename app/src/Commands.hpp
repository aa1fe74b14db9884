#pragma once
// The subcommands (docs/cli.md). Each returns the process exit code
// (0 ok / within thresholds, 1 outside thresholds); bad input throws core::InputError.
#include <optional>
#include <string>

#include "phongdiff/compare/Heatmap.hpp"
#include "phongdiff/compare/Metrics.hpp"
#include "phongdiff/report/Tolerance.hpp"
#include "phongdiff/scene/RenderOptions.hpp"

namespace phongdiff::app {

struct RenderArgs {
  std::string scene;  // path, or empty for the built-in default scene
  std::string renderer = "software";
  std::string backend = "llvmpipe";
  scene::RenderOptions options;
  std::optional<std::pair<int, int>> size;
  int repeat = 0;
  std::string output;
};

struct CompareArgs {
  std::string a, b;  // b is empty with a reference
  // --scene: B is this render (renderer, options, scene; "" the default scene) at A's size.
  std::optional<RenderArgs> reference;
  std::string json, heatmap;
  std::string mask;  // --mask: pixels to ignore (R > 0.5)
  double overThreshold = compare::CompareOptions{}.overThreshold;  // --over-threshold
  bool ignoreAa = false;                                           // --ignore-aa
  report::Tolerance tolerance;       // what the comparison must meet (docs/verdicts.md)
  std::string outDir;                // --out: the picture set (compare::writeComparisonPictures)
  compare::HeatmapOptions pictures;  // --colormap, --scale, --crop, --zoom
};

struct CheckArgs {
  RenderArgs render;  // renderer and output fields unused
  std::string outDir = "phongdiff-check";
  report::Tolerance tolerance;
  compare::HeatmapOptions pictures;  // of heatmap.png and summary.png
};

int runRender(const RenderArgs& args);
int runCompare(const CompareArgs& args);
int runCheck(const CheckArgs& args);

}  // namespace phongdiff::app
