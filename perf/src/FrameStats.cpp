#include "phongdiff/perf/FrameStats.hpp"

#include <algorithm>
#include <cmath>

namespace phongdiff::perf {

namespace {

double quantile(const std::vector<double>& sorted, double q) {
  const double at = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (sorted[hi] - sorted[lo]) * (at - static_cast<double>(lo));
}

}  // namespace

FrameStats frameStats(std::vector<double> ms) {
  FrameStats s;
  if (ms.empty()) return s;
  std::sort(ms.begin(), ms.end());
  s.frames = static_cast<int>(ms.size());
  s.minMs = ms.front();
  s.maxMs = ms.back();
  s.medianMs = quantile(ms, 0.5);
  s.p25Ms = quantile(ms, 0.25);
  s.p75Ms = quantile(ms, 0.75);
  return s;
}

nlohmann::json FrameStats::toJson() const {
  return {{"frames", frames}, {"median_ms", medianMs}, {"min_ms", minMs},  {"max_ms", maxMs},
          {"p25_ms", p25Ms},  {"p75_ms", p75Ms},       {"iqr_ms", iqrMs()}};
}

FrameStats FrameStats::fromJson(const nlohmann::json& j) {
  FrameStats s;
  s.frames = j.at("frames").get<int>();
  s.medianMs = j.at("median_ms").get<double>();
  s.minMs = j.at("min_ms").get<double>();
  s.maxMs = j.at("max_ms").get<double>();
  s.p25Ms = j.at("p25_ms").get<double>();
  s.p75Ms = j.at("p75_ms").get<double>();
  return s;
}

}  // namespace phongdiff::perf
