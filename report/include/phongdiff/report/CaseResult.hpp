#pragma once
// One compared case as the reports see it: the JUnit file, results.json and the HTML
// report of check, compare --out and regress are all written from a list of these.
#include <optional>
#include <string>
#include <vector>

#include "phongdiff/compare/Metrics.hpp"
#include "phongdiff/report/Tolerance.hpp"
#include "phongdiff/report/Verdict.hpp"

namespace phongdiff::report {

struct CaseResult {
  std::string name;
  Verdict verdict;
  Tolerance tolerance;
  std::optional<compare::Metrics> metrics;  // empty when the case did not run
  // PNG files relative to the report's directory; "" when absent (flip: the ꟻLIP map).
  std::string imageA, imageB, heatmap, signedHeatmap, flip;
  std::string labelA = "A", labelB = "B";
  std::string updateCommand;  // the command that rewrites this case's golden, or ""
  // What made each image, one line each ("GL: llvmpipe (...) on egl, device software");
  // the report shows them under the pictures (docs/report.md).
  std::vector<std::string> provenance;
  std::string error;     // the one-line fault when the case could not run, else ""
  double seconds = 0.0;  // wall time of the case
  bool failed() const { return !error.empty() || verdict.outcome == Outcome::Fail; }
};

}  // namespace phongdiff::report
