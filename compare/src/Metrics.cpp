#include "phongdiff/compare/Metrics.hpp"

namespace phongdiff::compare {

nlohmann::json Metrics::toJson() const {
  nlohmann::json j = all.toJson();
  j["width"] = width;
  j["height"] = height;
  j["identical"] = identical;
  j["covered_a"] = coveredA;
  j["covered_b"] = coveredB;
  j["masked_pixels"] = maskedPixels;
  j["edge_tolerance_px"] = edgeTolerancePx;
  j["excluded_pixels"] = excludedPixels;
  j["over_threshold"] = overThreshold;
  j["over_threshold_percent"] =
      all.pixels > 0 ? 100.0 * static_cast<double>(all.overThresholdPixels) / all.pixels : 0.0;
  if (ignoreAa) {  // only then: the JSON of a comparison without it is as it was
    j["ignore_aa"] = true;
    j["anti_aliased_pixels"] = antiAliasedPixels;
  }
  j["percentiles"] = percentiles ? percentiles->toJson() : nlohmann::json(nullptr);
  j["ssim"] = ssim ? nlohmann::json(*ssim) : nlohmann::json(nullptr);
  j["tolerant"] = tolerant.toJson();
  j["classes"] = classes.toJson();
  if (flip) j["flip"] = flip->toJson();
  return j;
}

}  // namespace phongdiff::compare
