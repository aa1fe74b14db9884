#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/Metrics.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "TestImages.hpp"
#include "phongdiff/core/InputError.hpp"

namespace phongdiff::compare {
namespace {
using ::testing::HasSubstr;
using ::testing::Not;

using test::filled;

TEST(Metrics, OnePixelOffByATenthInOneChannel) {
  const core::Image a = filled(10, 10, 0.5f, 0.5f, 0.5f);
  core::Image b = a;
  b.pixel(3, 7)[1] = 0.6f;  // G of x = 3, y = 7 (row 7 from the top)
  const Metrics m = compare(a, b).metrics;
  // 300 channel values, one off by 0.1: MSE = 0.01 / 300; 0.6f - 0.5f is 0.1 within 2.4e-8.
  EXPECT_NEAR(m.all.mse, 0.01 / 300.0, 1e-6 * 0.01 / 300.0);
  EXPECT_NEAR(m.all.rmse, std::sqrt(0.01 / 300.0), 1e-8);
  ASSERT_TRUE(m.all.psnrDb.has_value());
  EXPECT_NEAR(*m.all.psnrDb, 44.7712125, 1e-4);  // 10 log10(30000)
  EXPECT_NEAR(m.all.maxAbsError, 0.1, 1e-7);
  EXPECT_EQ(m.all.maxAbsErrorX, 3);
  EXPECT_EQ(m.all.maxAbsErrorY, 7);
  EXPECT_EQ(m.all.maxAbsErrorChannel, 1);
  EXPECT_NEAR(m.all.meanAbsError, 0.1 / 300.0, 1e-9);
  EXPECT_FALSE(m.identical);
  EXPECT_EQ(m.all.coverageMismatch, 0);
  EXPECT_EQ(m.all.pixels, 100);
  EXPECT_EQ(m.width, 10);
  EXPECT_EQ(m.height, 10);
}

TEST(Metrics, PerChannelFiguresAreOverThatChannelOnly) {
  const core::Image a = filled(10, 10, 0.5f, 0.5f, 0.5f);
  core::Image b = a;
  b.pixel(3, 7)[1] = 0.625f;  // exactly representable: error 0.125
  const Metrics m = compare(a, b).metrics;
  EXPECT_DOUBLE_EQ(m.all.mse, 0.015625 / 300.0);
  EXPECT_DOUBLE_EQ(m.all.perChannel[1].mse, 0.015625 / 100.0);
  EXPECT_DOUBLE_EQ(m.all.perChannel[1].rmse, 0.0125);
  EXPECT_NEAR(*m.all.perChannel[1].psnrDb, 10.0 * std::log10(6400.0), 1e-12);
  EXPECT_DOUBLE_EQ(m.all.perChannel[1].maxAbsError, 0.125);
  EXPECT_DOUBLE_EQ(m.all.perChannel[1].meanAbsError, 0.00125);
  for (int c : {0, 2}) {
    EXPECT_EQ(m.all.perChannel[c].mse, 0.0);
    EXPECT_FALSE(m.all.perChannel[c].psnrDb.has_value());
    EXPECT_EQ(m.all.perChannel[c].maxAbsError, 0.0);
  }
  const nlohmann::json j = m.toJson();
  EXPECT_TRUE(j["per_channel"]["r"]["psnr_db"].is_null());
  EXPECT_DOUBLE_EQ(j["per_channel"]["g"]["mse"].get<double>(), 0.015625 / 100.0);
}

TEST(Metrics, IdenticalImagesHaveNullPsnr) {
  const core::Image a = filled(8, 6, 0.2f, 0.4f, 0.6f);
  const Metrics m = compare(a, a).metrics;
  EXPECT_TRUE(m.identical);
  EXPECT_FALSE(m.all.psnrDb.has_value());
  EXPECT_EQ(m.all.mse, 0.0);
  EXPECT_EQ(m.all.maxAbsErrorChannel, -1);
  const nlohmann::json j = m.toJson();
  EXPECT_TRUE(j["identical"].get<bool>());
  EXPECT_TRUE(j["psnr_db"].is_null());
  EXPECT_TRUE(j["max_abs_error_at"].is_null());
  EXPECT_EQ(j["width"], 8);
  EXPECT_EQ(j["height"], 6);
}

TEST(Metrics, CoverageMismatchIsAlphaAboveHalfInOnlyOne) {
  const core::Image a = filled(10, 10, 0.5f, 0.5f, 0.5f, 1.0f);
  core::Image b = a;
  b.pixel(0, 0)[3] = 0.0f;
  b.pixel(9, 0)[3] = 0.0f;
  b.pixel(0, 9)[3] = 0.0f;
  b.pixel(5, 5)[3] = 0.5f;   // not > 0.5: uncovered
  b.pixel(6, 6)[3] = 0.51f;  // covered
  const Metrics m = compare(a, b).metrics;
  EXPECT_EQ(m.all.coverageMismatch, 4);
  EXPECT_EQ(m.coveredA, 100);
  EXPECT_EQ(m.coveredB, 96);
  EXPECT_EQ(m.all.mse, 0.0);  // same RGB
  EXPECT_FALSE(m.identical);  // but the coverage differs
  EXPECT_EQ(m.toJson()["coverage_mismatch"], 4);
}

TEST(Metrics, FirstMaximumInRowMajorOrderIsReported) {
  const core::Image a = filled(5, 5, 0.0f, 0.0f, 0.0f);
  core::Image b = a;
  b.pixel(4, 1)[2] = 0.5f;
  b.pixel(1, 3)[0] = 0.5f;
  b.pixel(2, 1)[2] = 0.25f;
  const Metrics m = compare(a, b).metrics;
  EXPECT_EQ(m.all.maxAbsErrorX, 4);
  EXPECT_EQ(m.all.maxAbsErrorY, 1);
  EXPECT_EQ(m.all.maxAbsErrorChannel, 2);
  const nlohmann::json at = m.toJson()["max_abs_error_at"];
  EXPECT_EQ(at["x"], 4);
  EXPECT_EQ(at["y"], 1);
  EXPECT_EQ(at["channel"], 2);
}

TEST(Metrics, SizeMismatchThrowsNamingBothSizes) {
  try {
    compare(filled(512, 512, 0, 0, 0), filled(256, 128, 0, 0, 0));
    FAIL() << "no exception";
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "image sizes differ: 512x512 vs 256x128");
  }
}

TEST(Metrics, NonFiniteValuesCountAsMaximalErrorAndNeverNaN) {
  const core::Image a = filled(10, 10, 0.5f, 0.5f, 0.5f);
  core::Image b = a;
  b.pixel(2, 3)[0] = std::numeric_limits<float>::quiet_NaN();
  b.pixel(4, 4)[3] = std::numeric_limits<float>::infinity();  // alpha only: counted, no RGB error
  const Metrics m = compare(a, b).metrics;
  EXPECT_EQ(m.all.nonFinite, 2);
  EXPECT_DOUBLE_EQ(m.all.mse, 1.0 / 300.0);
  EXPECT_DOUBLE_EQ(m.all.maxAbsError, 1.0);
  EXPECT_EQ(m.all.maxAbsErrorX, 2);
  EXPECT_EQ(m.all.maxAbsErrorY, 3);
  EXPECT_FALSE(m.identical);
  ASSERT_TRUE(m.all.psnrDb.has_value());
  EXPECT_TRUE(std::isfinite(*m.all.psnrDb));
  const std::string text = m.toJson().dump();
  EXPECT_THAT(text, Not(HasSubstr("nan")));
  EXPECT_THAT(text, Not(HasSubstr("NaN")));
  EXPECT_EQ(m.toJson()["non_finite"], 2);
}

TEST(Metrics, NegativeEdgeToleranceThrows) {
  const core::Image a = filled(4, 4, 0, 0, 0);
  EXPECT_THROW(compare(a, a, {.edgeTolerancePx = -1}), core::InputError);
}

TEST(Metrics, JsonCarriesAllTopLevelKeys) {
  const core::Image a = filled(4, 4, 0, 0, 0);
  const nlohmann::json j = compare(a, a).metrics.toJson();
  for (const char* key :
       {"psnr_db", "identical", "mse", "rmse", "max_abs_error", "max_abs_error_at",
        "mean_abs_error", "coverage_mismatch", "per_channel", "width", "height", "covered_a",
        "covered_b", "non_finite", "pixels", "edge_tolerance_px", "excluded_pixels", "tolerant"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* c : {"r", "g", "b"}) EXPECT_TRUE(j["per_channel"].contains(c)) << c;
}

}  // namespace
}  // namespace phongdiff::compare
