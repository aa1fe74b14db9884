#pragma once
// `phongdiff check [SCENE]`: software and GL render the scene, are compared and judged,
// with the oracle as the model's ground truth; the set of pictures, metrics.json and
// report.html in one output directory (docs/cli.md).
#include <optional>
#include <string>

#include "Command.hpp"
#include "FlipOptionGroup.hpp"
#include "MemoryOption.hpp"
#include "PictureOptionGroup.hpp"
#include "RenderArgs.hpp"
#include "RenderOptionGroup.hpp"
#include "ToleranceOptionGroup.hpp"
#include "phongdiff/compare/FlipOptions.hpp"
#include "phongdiff/compare/Heatmap.hpp"
#include "phongdiff/report/Tolerance.hpp"

namespace phongdiff::app {

struct CheckArgs {
  RenderArgs render;  // renderer and output fields unused
  std::string outDir = "phongdiff-check";
  bool termsGrid = false;  // --terms-grid: terms.png and terms.json too
  report::Tolerance tolerance;
  compare::HeatmapOptions pictures;          // of heatmap.png and summary.png
  std::optional<compare::FlipOptions> flip;  // --flip: the GL image is ꟻLIP's reference
};

class CheckCommand final : public Command {
 public:
  CLI::App& addTo(CLI::App& cli) override;
  int run() override;

 private:
  CheckArgs args_;
  RenderOptionGroup render_;
  ToleranceOptionGroup tolerance_;
  PictureOptionGroup pictures_;
  FlipOptionGroup flip_;
  MemoryOption memory_;
};

// 0, or 1 when the verdict fails.
int runCheck(const CheckArgs& args);

}  // namespace phongdiff::app
