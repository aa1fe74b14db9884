#pragma once
// DIR/results.json of a regress run (docs/regress.md): the suite, then per case its
// metrics, verdict, tolerance, golden path and key, what happened to the golden and time.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "RegressRecord.hpp"
#include "phongdiff/report/RegressOptions.hpp"
#include "phongdiff/report/Suite.hpp"

namespace phongdiff::report {

nlohmann::json resultsJson(const Suite& suite, const RegressOptions& options,
                           const std::vector<RegressRecord>& records);

}  // namespace phongdiff::report
