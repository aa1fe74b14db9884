#include "phongdiff/report/ComparisonJson.hpp"

namespace phongdiff::report {

nlohmann::json comparisonJson(const compare::Comparison& comparison, const Tolerance& tolerance,
                              const Verdict& verdict) {
  nlohmann::json j = comparison.toJson();
  j["tolerance"] = tolerance.toJson();
  j["verdict"] = verdict.toJson();
  j["pass"] = verdict.exitCode() == 0;
  return j;
}

}  // namespace phongdiff::report
