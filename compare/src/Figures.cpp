#include "phongdiff/compare/Figures.hpp"

namespace phongdiff::compare {

namespace {

nlohmann::json optionalNumber(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json maxAbsErrorAtJson(int x, int y, int channel) {
  return channel < 0 ? nlohmann::json(nullptr)
                     : nlohmann::json{{"x", x}, {"y", y}, {"channel", channel}};
}

nlohmann::json ChannelMetrics::toJson() const {
  return {{"mse", mse},
          {"rmse", rmse},
          {"psnr_db", optionalNumber(psnrDb)},
          {"max_abs_error", maxAbsError},
          {"mean_abs_error", meanAbsError},
          {"mean_signed_error", meanSignedError}};
}

std::optional<double> Figures::aBrighterShare() const {
  if (differingPixels == 0) return std::nullopt;
  return static_cast<double>(aBrighterPixels) / static_cast<double>(differingPixels);
}

nlohmann::json Figures::toJson() const {
  nlohmann::json j;
  j["pixels"] = pixels;
  j["mse"] = mse;
  j["rmse"] = rmse;
  j["psnr_db"] = optionalNumber(psnrDb);
  j["max_abs_error"] = maxAbsError;
  j["max_abs_error_at"] = maxAbsErrorAtJson(maxAbsErrorX, maxAbsErrorY, maxAbsErrorChannel);
  j["mean_abs_error"] = meanAbsError;
  j["per_channel"] = {
      {"r", perChannel[0].toJson()}, {"g", perChannel[1].toJson()}, {"b", perChannel[2].toJson()}};
  j["coverage_mismatch"] = coverageMismatch;
  j["non_finite"] = nonFinite;
  j["mean_signed_error"] = meanSignedError;
  j["differing_pixels"] = differingPixels;
  j["a_brighter_pixels"] = aBrighterPixels;
  j["a_brighter_share"] = optionalNumber(aBrighterShare());
  j["over_threshold_pixels"] = overThresholdPixels;
  return j;
}

}  // namespace phongdiff::compare
