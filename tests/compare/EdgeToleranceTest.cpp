#include <gtest/gtest.h>

#include <numeric>

#include "TestImages.hpp"
#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/EdgeMask.hpp"
#include "phongdiff/compare/Metrics.hpp"

namespace phongdiff::compare {
namespace {

long count(const std::vector<std::uint8_t>& mask) {
  return std::accumulate(mask.begin(), mask.end(), 0L);
}

// Covered 5x5 square at x, y in [2, 6] of a 10x10 image.
core::Image square() {
  core::Image image = test::filled(10, 10, 1, 1, 1, 0);
  for (int y = 2; y <= 6; ++y)
    for (int x = 2; x <= 6; ++x) image.pixel(x, y)[3] = 1.0f;
  return image;
}

TEST(EdgeMask, ZeroToleranceExcludesNothing) {
  const core::Image s = square();
  EXPECT_EQ(count(edgeExclusionMask(s, s, 0)), 0);
}

TEST(EdgeMask, OnePixelIsBothSidesOfTheSilhouette) {
  const core::Image s = square();
  const auto mask = edgeExclusionMask(s, s, 1);
  // Inner border ring 16 + 5 outside pixels along each side (no diagonal corners) = 36.
  EXPECT_EQ(count(mask), 36);
  EXPECT_EQ(mask[2 * 10 + 2], 1);  // inner corner
  EXPECT_EQ(mask[1 * 10 + 4], 1);  // outside, above the top side
  EXPECT_EQ(mask[1 * 10 + 1], 0);  // outside diagonal corner: no 4-neighbour differs
  EXPECT_EQ(mask[4 * 10 + 4], 0);  // centre
}

TEST(EdgeMask, TwoPixelsGrowByOneChebyshevRing) {
  const core::Image s = square();
  const auto mask = edgeExclusionMask(s, s, 2);
  // Inside: 25 minus the centre = 24. Outside: [1,7]x[0,8] u [0,8]x[1,7] (77) minus 25 = 52.
  EXPECT_EQ(count(mask), 76);
  EXPECT_EQ(mask[4 * 10 + 4], 0);
  EXPECT_EQ(mask[0 * 10 + 1], 1);
  EXPECT_EQ(mask[0 * 10 + 0], 0);
}

TEST(EdgeMask, EdgesOfEitherImageCount) {
  // Edge between columns 4|5 in a and 5|6 in b: columns 4, 5, 6 at one pixel.
  const auto mask =
      edgeExclusionMask(test::leftCovered(10, 10, 5), test::leftCovered(10, 10, 6), 1);
  EXPECT_EQ(count(mask), 30);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x) EXPECT_EQ(mask[y * 10 + x], x >= 4 && x <= 6) << x << "," << y;
}

TEST(Metrics, EdgeToleranceReportsBothAllAndTolerantFigures) {
  const core::Image a = test::leftCovered(10, 10, 5);
  core::Image b = test::leftCovered(10, 10, 6);  // column 5: shaded 0.5 vs background 1
  b.pixel(1, 1)[0] = 0.5f + 0.125f;              // an interior error, away from the edge
  const Metrics m = compare(a, b, {.edgeTolerancePx = 1}).metrics;
  EXPECT_EQ(m.edgeTolerancePx, 1);
  EXPECT_EQ(m.excludedPixels, 30);
  // All pixels: column 5 has 10 pixels x 3 channels off by 0.5, plus the interior one.
  EXPECT_EQ(m.all.coverageMismatch, 10);
  EXPECT_DOUBLE_EQ(m.all.mse, (30 * 0.25 + 0.015625) / 300.0);
  EXPECT_DOUBLE_EQ(m.all.maxAbsError, 0.5);
  EXPECT_EQ(m.all.maxAbsErrorX, 5);
  EXPECT_EQ(m.all.maxAbsErrorY, 0);
  // Tolerant: the edge columns are gone, the interior error remains.
  EXPECT_EQ(m.tolerant.pixels, 70);
  EXPECT_EQ(m.tolerant.coverageMismatch, 0);
  EXPECT_DOUBLE_EQ(m.tolerant.mse, 0.015625 / 210.0);
  EXPECT_DOUBLE_EQ(m.tolerant.maxAbsError, 0.125);
  EXPECT_EQ(m.tolerant.maxAbsErrorX, 1);
  EXPECT_EQ(m.tolerant.maxAbsErrorY, 1);
  const nlohmann::json j = m.toJson();
  EXPECT_EQ(j["excluded_pixels"], 30);
  EXPECT_EQ(j["tolerant"]["pixels"], 70);
  EXPECT_DOUBLE_EQ(j["tolerant"]["max_abs_error"].get<double>(), 0.125);
}

TEST(Metrics, WithoutToleranceTolerantEqualsAll) {
  const core::Image a = test::leftCovered(10, 10, 5);
  const core::Image b = test::leftCovered(10, 10, 6);
  const Metrics m = compare(a, b).metrics;
  EXPECT_EQ(m.excludedPixels, 0);
  EXPECT_EQ(m.tolerant.pixels, 100);
  EXPECT_EQ(m.tolerant.mse, m.all.mse);
  EXPECT_EQ(m.tolerant.coverageMismatch, m.all.coverageMismatch);
  EXPECT_EQ(m.all.pixels, 100);
}

TEST(Metrics, LargeCoverageDifferenceIsNotExcusedByTolerance) {
  // b misses a 4x4 block well inside a's coverage: only its rim is an edge.
  const core::Image a = test::filled(12, 12, 0.5f, 0.5f, 0.5f, 1.0f);
  core::Image b = a;
  for (int y = 4; y < 8; ++y)
    for (int x = 4; x < 8; ++x) b.pixel(x, y)[3] = 0.0f;
  const Metrics m = compare(a, b, {.edgeTolerancePx = 1}).metrics;
  EXPECT_EQ(m.all.coverageMismatch, 16);
  // The block's ring of 12 and the 16 pixels around it are edge pixels; its 2x2 core is not.
  EXPECT_EQ(m.excludedPixels, 28);
  EXPECT_EQ(m.tolerant.coverageMismatch, 4);
}

}  // namespace
}  // namespace phongdiff::compare
