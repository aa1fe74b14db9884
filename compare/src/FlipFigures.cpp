#include "phongdiff/compare/FlipFigures.hpp"

#include <cmath>

namespace phongdiff::compare {

namespace {

nlohmann::json finiteOrNull(float v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

}  // namespace

nlohmann::json FlipFigures::toJson() const {
  nlohmann::json j{{"mode", flipModeName(mode)},
                   {"ppd", ppd},
                   {"mean", mean},
                   {"weighted_median", weightedMedian},
                   {"weighted_q1", weightedQ1},
                   {"weighted_q3", weightedQ3},
                   {"min", min},
                   {"max", max},
                   {"histogram", histogram}};
  if (exposures)
    j["exposures"] = {{"start", finiteOrNull(exposures->start)},
                      {"stop", finiteOrNull(exposures->stop)},
                      {"count", exposures->count}};
  return j;
}

}  // namespace phongdiff::compare
