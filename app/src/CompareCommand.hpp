#pragma once
// `phongdiff compare A B` and `compare A --scene SCENE` (docs/cli.md): the metrics of two
// images, their verdict against a tolerance, pictures and a report.
#include <optional>
#include <string>

#include "Command.hpp"
#include "CompareSceneOptions.hpp"
#include "FlipOptionGroup.hpp"
#include "MemoryOption.hpp"
#include "PictureOptionGroup.hpp"
#include "RenderArgs.hpp"
#include "ToleranceOptionGroup.hpp"
#include "phongdiff/compare/Heatmap.hpp"
#include "phongdiff/compare/Metrics.hpp"
#include "phongdiff/report/Tolerance.hpp"

namespace phongdiff::app {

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
  FlipArgs flip;                     // --flip and its options: A is ꟻLIP's reference
};

class CompareCommand final : public Command {
 public:
  CLI::App& addTo(CLI::App& cli) override;
  int run() override;

 private:
  CompareArgs args_;
  CompareSceneOptions reference_;
  ToleranceOptionGroup tolerance_;
  PictureOptionGroup pictures_;
  FlipOptionGroup flip_;
  MemoryOption memory_;
};

// 0, or 1 when the verdict fails.
int runCompare(const CompareArgs& args);

}  // namespace phongdiff::app
