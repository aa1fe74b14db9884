#pragma once
// The tables of one case in the HTML report (docs/report.md), from the typed figures: metrics,
// differences by cause, ꟻLIP, the verdict's checks and the tolerance.
#include <string>

#include <nlohmann/json.hpp>

#include "phongdiff/compare/Metrics.hpp"
#include "phongdiff/report/Tolerance.hpp"
#include "phongdiff/report/Verdict.hpp"

namespace phongdiff::report {

std::string metricsTable(const compare::Metrics& m);
std::string classesTable(const compare::DifferenceClasses& c);
std::string flipTable(const compare::FlipFigures& f);
std::string checksTable(const Verdict& v);
// The tolerance that was applied, and beside it the tightest one that would still pass.
std::string toleranceTable(const Tolerance& t, const nlohmann::json& tightest);

}  // namespace phongdiff::report
