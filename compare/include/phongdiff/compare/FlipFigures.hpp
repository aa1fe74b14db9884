#pragma once
// The pooled figures of a ꟻLIP error map, as the reference tool pools them (docs/flip.md).
#include <array>
#include <optional>

#include <nlohmann/json.hpp>

#include "phongdiff/compare/FlipOptions.hpp"

namespace phongdiff::compare {

// HDR-FLIP's exposures: `count` exposures from start to stop (in stops, evenly spaced),
// taken from the reference image's luminance. count is 0 when the range has no finite end
// (the reference's median or largest luminance is not positive): no exposure is evaluated and
// the map is 0, as the reference computes it (docs/flip.md, "Black references").
struct FlipExposures {
  float start = 0.0f;
  float stop = 0.0f;
  int count = 0;
};

inline constexpr int kFlipHistogramBuckets = 100;

struct FlipFigures {
  FlipMode mode = FlipMode::Ldr;
  float ppd = 0.0f;
  ToneMapper toneMapper = ToneMapper::Aces;  // HDR only (not in the JSON)
  // Pooled in float as the reference tool pools them: the mean sums the map row by row; the
  // weighted percentiles (each pixel weighted by its own value) sum it in ascending order.
  double mean = 0.0;
  double weightedMedian = 0.0;
  double weightedQ1 = 0.0;
  double weightedQ3 = 0.0;
  double min = 0.0;
  double max = 0.0;
  // Pixels per 0.01 of error, [0, 0.01), [0.01, 0.02), ..., [0.99, 1].
  std::array<long, kFlipHistogramBuckets> histogram{};
  std::optional<FlipExposures> exposures;  // HDR only

  // {"mode", "ppd", "mean", "weighted_median", "weighted_q1", "weighted_q3", "min", "max",
  //  "histogram": [100 counts]}; HDR adds "exposures": {"start", "stop", "count"} (start and
  //  stop null where they are not finite).
  nlohmann::json toJson() const;
};

}  // namespace phongdiff::compare
