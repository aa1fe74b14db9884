#pragma once
// The error figures of one comparison over one set of pixels: all pixels, those left after
// the edge tolerance, or one difference class (see Metrics.hpp, docs/metrics.md). One type
// for every set, so that every set has every figure.
#include <nlohmann/json.hpp>
#include <optional>

namespace phongdiff::compare {

// {x, y, channel} of the largest error, or null when channel is -1 (no error):
// the one form of "max_abs_error_at" in every JSON the module writes.
nlohmann::json maxAbsErrorAtJson(int x, int y, int channel);

struct ChannelMetrics {
  double mse = 0.0;
  double rmse = 0.0;
  std::optional<double> psnrDb;  // 10 log10(1 / mse); nullopt when mse == 0
  double maxAbsError = 0.0;
  double meanAbsError = 0.0;
  double meanSignedError = 0.0;  // mean of a - b (NaN/Inf: +1 in a, -1 in b only)

  // {mse, rmse, psnr_db (null when mse 0), max_abs_error, mean_abs_error, mean_signed_error}
  nlohmann::json toJson() const;
};

struct Figures {
  long pixels = 0;   // pixels these figures are taken over
  double mse = 0.0;  // pooled over R, G, B and all the pixels; 0 for no pixels
  double rmse = 0.0;
  std::optional<double> psnrDb;  // nullopt when mse == 0 (JSON null)
  double maxAbsError = 0.0;
  // First pixel (row-major, row 0 at the top) and channel (0 R, 1 G, 2 B) with the
  // largest |a - b|; -1 when max_abs_error is 0.
  int maxAbsErrorX = -1;
  int maxAbsErrorY = -1;
  int maxAbsErrorChannel = -1;
  double meanAbsError = 0.0;     // over R, G, B and all the pixels
  ChannelMetrics perChannel[3];  // R, G, B
  long coverageMismatch = 0;     // alpha > 0.5 in one image and not in the other
  long nonFinite = 0;            // pixels with a NaN/Inf value in either image (counted as error 1)
  // Signed: the mean of a - b over R, G, B and all the pixels (+: A brighter), the pixels
  // with a pixel error > 0 and those of them where the sum over R, G, B of a - b is > 0.
  double meanSignedError = 0.0;
  long differingPixels = 0;
  long aBrighterPixels = 0;
  // Pixels whose pixel error (max over R, G, B) is above CompareOptions::over_threshold.
  long overThresholdPixels = 0;

  // a_brighter_pixels / differing_pixels; nullopt when no pixel differs.
  std::optional<double> aBrighterShare() const;

  // Keys: pixels, mse, rmse, psnr_db, max_abs_error, max_abs_error_at ({x, y,
  // channel} or null), mean_abs_error, per_channel {r, g, b}, coverage_mismatch, non_finite,
  // mean_signed_error, differing_pixels, a_brighter_pixels, a_brighter_share (or null),
  // over_threshold_pixels.
  nlohmann::json toJson() const;
};

}  // namespace phongdiff::compare
