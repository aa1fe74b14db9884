#pragma once
// The frame times of one row: median and spread of the timed frames (after warm-up).
#include <vector>

#include <nlohmann/json.hpp>

namespace phongdiff::perf {

struct FrameStats {
  int frames = 0;  // timed frames
  double medianMs = 0.0;
  double minMs = 0.0;
  double maxMs = 0.0;
  double p25Ms = 0.0;  // the spread: interquartile range p75 - p25
  double p75Ms = 0.0;
  double iqrMs() const { return p75Ms - p25Ms; }
  // {frames, median_ms, min_ms, max_ms, p25_ms, p75_ms, iqr_ms}
  nlohmann::json toJson() const;
  static FrameStats fromJson(const nlohmann::json& j);
};

// Quantiles by linear interpolation between order statistics (numpy's default); an empty
// list gives all zeros.
FrameStats frameStats(std::vector<double> ms);

}  // namespace phongdiff::perf
