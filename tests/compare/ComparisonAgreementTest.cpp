// compare() against numpy and scikit-image on image pairs phongdiff did not make:
// scikit-image's sample photographs and distorted copies (noise, blur, shift, JPEG-like
// quantisation), written and measured by tests/compare/pairs_reference.py.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/ImageIO.hpp"

namespace phongdiff::compare {
namespace {

const std::string kPairs = std::string(PHONGDIFF_SOURCE_DIR) + "/tests/compare/data/pairs/";

nlohmann::json reference() {
  std::ifstream in(kPairs + "reference.json");
  return nlohmann::json::parse(in);
}

TEST(ComparisonAgreement, EveryFigureMatchesNumpyAndScikitImageOnPhotographPairs) {
  const nlohmann::json ref = reference();
  ASSERT_EQ(ref["pairs"].size(), 16u);
  double worst_ssim = 0.0, worst_psnr = 0.0, worst_mse = 0.0, worst_max = 0.0;
  for (const nlohmann::json& pair : ref["pairs"]) {
    SCOPED_TRACE(pair["b"].get<std::string>());
    const core::Image a = readImage(kPairs + pair["a"].get<std::string>());
    const core::Image b = readImage(kPairs + pair["b"].get<std::string>());
    const Metrics m = compare(a, b).metrics;
    EXPECT_NEAR(m.all.mse, pair["mse"].get<double>(), 1e-9);
    ASSERT_TRUE(m.all.psnrDb.has_value());
    EXPECT_NEAR(*m.all.psnrDb, pair["psnr_db"].get<double>(), 1e-9);
    EXPECT_NEAR(m.all.maxAbsError, pair["max_abs_error"].get<double>(), 1e-9);
    EXPECT_NEAR(m.all.meanAbsError, pair["mean_abs_error"].get<double>(), 1e-9);
    EXPECT_EQ(m.all.overThresholdPixels, pair["over_threshold_pixels"].get<long>());
    ASSERT_TRUE(m.percentiles.has_value());
    // Nearest rank picks one pixel's float error: exactly numpy's value.
    EXPECT_EQ(m.percentiles->p50, pair["percentiles"]["p50"].get<double>());
    EXPECT_EQ(m.percentiles->p90, pair["percentiles"]["p90"].get<double>());
    EXPECT_EQ(m.percentiles->p99, pair["percentiles"]["p99"].get<double>());
    EXPECT_EQ(m.percentiles->p999, pair["percentiles"]["p99_9"].get<double>());
    ASSERT_TRUE(m.ssim.has_value());
    EXPECT_NEAR(*m.ssim, pair["ssim"].get<double>(), 1e-4);
    worst_ssim = std::max(worst_ssim, std::abs(*m.ssim - pair["ssim"].get<double>()));
    worst_psnr = std::max(worst_psnr, std::abs(*m.all.psnrDb - pair["psnr_db"].get<double>()));
    worst_mse = std::max(worst_mse, std::abs(m.all.mse - pair["mse"].get<double>()));
    worst_max =
        std::max(worst_max, std::abs(m.all.maxAbsError - pair["max_abs_error"].get<double>()));
  }
  // Printed for docs/metrics.md: the measured agreement, not just the bound.
  std::printf("max |ours - reference|: SSIM %.3g, PSNR %.3g dB, MSE %.3g, max error %.3g\n",
              worst_ssim, worst_psnr, worst_mse, worst_max);
}

}  // namespace
}  // namespace phongdiff::compare
