#pragma once
// What compare and check print of a comparison and its verdict (docs/metrics.md "The
// printed summary", docs/verdicts.md); the lines themselves come from the libraries.
#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/report/Verdict.hpp"

namespace phongdiff::app {

// compare::summaryLines, indented.
void printSummary(const compare::Comparison& comparison);

// The verdict's lines; returns its exit code.
int printVerdict(const report::Verdict& verdict);

}  // namespace phongdiff::app
