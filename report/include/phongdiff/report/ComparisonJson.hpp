#pragma once
// The JSON of one judged comparison, as `compare --json` and comparison.json write it
// (docs/metrics.md): the comparison's figures with the tolerance, the verdict and "pass".
#include <nlohmann/json.hpp>

#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/report/Tolerance.hpp"
#include "phongdiff/report/Verdict.hpp"

namespace phongdiff::report {

// Comparison::toJson() with "tolerance", "verdict" and "pass" (the verdict's exit code is 0).
nlohmann::json comparisonJson(const compare::Comparison& comparison, const Tolerance& tolerance,
                              const Verdict& verdict);

}  // namespace phongdiff::report
