#pragma once
// Percentiles of the per-pixel error (docs/metrics.md, "Percentiles").
#include <nlohmann/json.hpp>

namespace phongdiff::compare {

// Nearest rank over the n pixels compared: the p-th percentile is the k-th smallest per-pixel
// error (the error map's value, max over R, G, B as a float), k = max(1, ceil(p / 100 * n)).
// Exact: every value is one of the pixels' errors.
struct ErrorPercentiles {
  double p50 = 0.0;
  double p90 = 0.0;
  double p99 = 0.0;
  double p999 = 0.0;

  nlohmann::json toJson() const {
    return {{"p50", p50}, {"p90", p90}, {"p99", p99}, {"p99_9", p999}};
  }
};

}  // namespace phongdiff::compare
