#pragma once
// The tolerance options of compare and check (docs/verdicts.md): a --tolerance preset and
// one option per field of report::Tolerance, each accepting what the same field of a
// suite file accepts (report::toleranceValueProblem).
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "phongdiff/report/Tolerance.hpp"

namespace phongdiff::app {

class ToleranceOptionGroup {
 public:
  void addTo(CLI::App& cmd);
  // After the parse: the preset (or the command's `fallback` without one), with every
  // option given replacing its field.
  report::Tolerance tolerance(const report::Tolerance& fallback) const;

 private:
  std::string preset_;
  std::optional<double> fail_, failpercent_, hardfail_, warn_, warnpercent_, badThreshold_,
      positionThreshold_, minPsnrDb_, maxError_, maxCoverageMismatch_, maxFlipMean_, maxFlipMax_;
  std::optional<long> maxBadPixels_;
  std::optional<int> positionRadius_, edgeTolerancePx_;
};

}  // namespace phongdiff::app
