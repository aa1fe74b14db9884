// compare(): the one pass and the figures it adds (docs/metrics.md).
#include "phongdiff/compare/Comparison.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "TestImages.hpp"
#include "phongdiff/compare/StructuralSimilarity.hpp"
#include "phongdiff/core/InputError.hpp"

namespace phongdiff::compare {
namespace {

using test::filled;

// A render-like pair: random colours, a covered disc in each (offset by a pixel, so there are
// coverage edges), triangle ids by quadrant with a few swapped, small and large errors.
std::pair<core::Image, core::Image> randomPair(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> colour(0.0f, 1.0f), small(-1e-3f, 1e-3f);
  core::Image a(w, h), b(w, h);
  a.primitive.assign(static_cast<std::size_t>(w) * h, -1);
  b.primitive = a.primitive;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      const bool in_a = std::hypot(x - w / 2.0, y - h / 2.0) < w / 3.0;
      const bool in_b = std::hypot(x - w / 2.0 - 1, y - h / 2.0) < w / 3.0;
      float* pa = a.pixel(x, y);
      float* pb = b.pixel(x, y);
      for (int c = 0; c < 3; ++c) {
        pa[c] = colour(rng);
        pb[c] = rng() % 4 == 0 ? colour(rng) : pa[c] + (rng() % 2 ? small(rng) : 0.0f);
      }
      pa[3] = in_a ? 1.0f : 0.0f;
      pb[3] = in_b ? 1.0f : 0.0f;
      const int quadrant = (x < w / 2) + 2 * (y < h / 2);
      if (in_a) a.primitive[i] = quadrant;
      if (in_b) b.primitive[i] = rng() % 50 == 0 ? quadrant + 1 : quadrant;
    }
  return {a, b};
}

TEST(Comparison, FiguresAndErrorMapAreBitIdenticalForEveryThreadCount) {
  const auto [a, b] = randomPair(97, 131, 7);
  core::Image mask = filled(97, 131, 0, 0, 0);
  for (int x = 10; x < 30; ++x) mask.pixel(x, 40)[0] = 1.0f;
  CompareOptions options{.edgeTolerancePx = 2, .mask = &mask, .threads = 1};
  const Comparison one = compare(a, b, options);
  ASSERT_GT(one.metrics.classes.visibility.pixels, 0);
  ASSERT_GT(one.metrics.classes.coverage.pixels, 0);
  for (int threads : {2, 3, 5, 8, 64}) {
    options.threads = threads;
    const Comparison c = compare(a, b, options);
    EXPECT_EQ(c.toJson().dump(), one.toJson().dump()) << threads << " threads";
    EXPECT_EQ(c.errors.error, one.errors.error);
    EXPECT_EQ(c.errors.signedErrors, one.errors.signedErrors);  // empty: the signs are flags
    EXPECT_EQ(c.errors.flags, one.errors.flags);
  }
}

TEST(Comparison, ClassesAddUpToAllAndCoveredBothIsTheirCoveredPart) {
  const auto [a, b] = randomPair(64, 48, 11);
  const Metrics m = compare(a, b).metrics;
  const DifferenceClasses& d = m.classes;
  EXPECT_EQ(d.coverage.pixels + d.visibility.pixels + d.shading.pixels + d.quantization.pixels +
                d.background.pixels + d.equal.pixels,
            m.all.pixels);
  long both = 0;
  double max_both = 0.0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x)
      if (a.pixel(x, y)[3] > 0.5f && b.pixel(x, y)[3] > 0.5f) {
        ++both;
        for (int c = 0; c < 3; ++c)
          max_both = std::max(max_both, std::fabs(double(a.pixel(x, y)[c]) - b.pixel(x, y)[c]));
      }
  EXPECT_EQ(d.coveredBoth.pixels, both);
  EXPECT_EQ(d.coveredBoth.maxAbsError, max_both);
  EXPECT_EQ(d.coverage.coverageMismatch, d.coverage.pixels);
  EXPECT_EQ(m.all.coverageMismatch, d.coverage.pixels);
  // The all-pixel maximum is the largest of the classes' maxima, at the same place.
  double max_class = 0.0;
  for (const Figures* f :
       {&d.coverage, &d.visibility, &d.shading, &d.quantization, &d.background, &d.equal})
    max_class = std::max(max_class, f->maxAbsError);
  EXPECT_EQ(m.all.maxAbsError, max_class);
}

TEST(Comparison, PercentilesAreTheNearestRankOfThePixelErrors) {
  // Pixel k (k = 0 .. 99) has error k / 128 in R (exact in float): the p-th percentile is
  // the ceil(p / 100 * 100)-th smallest, i.e. (ceil(p) - 1) / 128.
  core::Image a = filled(10, 10, 0, 0, 0), b = a;
  for (int k = 0; k < 100; ++k) b.pixel(k % 10, k / 10)[0] = k / 128.0f;
  const Metrics m = compare(a, b).metrics;
  ASSERT_TRUE(m.percentiles.has_value());
  EXPECT_EQ(m.percentiles->p50, 49 / 128.0);
  EXPECT_EQ(m.percentiles->p90, 89 / 128.0);
  EXPECT_EQ(m.percentiles->p99, 98 / 128.0);
  EXPECT_EQ(m.percentiles->p999, 99 / 128.0);
  const nlohmann::json j = m.toJson()["percentiles"];
  EXPECT_EQ(j["p99_9"], 99 / 128.0);
}

TEST(Comparison, PercentilesAgreeWithSortingThePixelErrors) {
  const auto [a, b] = randomPair(123, 77, 5);
  const Comparison c = compare(a, b);
  std::vector<float> sorted = c.errors.error;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  const auto rank = [n](std::size_t per_mille) { return (per_mille * n + 999) / 1000 - 1; };
  ASSERT_TRUE(c.metrics.percentiles.has_value());
  EXPECT_EQ(c.metrics.percentiles->p50, sorted[rank(500)]);
  EXPECT_EQ(c.metrics.percentiles->p90, sorted[rank(900)]);
  EXPECT_EQ(c.metrics.percentiles->p99, sorted[rank(990)]);
  EXPECT_EQ(c.metrics.percentiles->p999, sorted[rank(999)]);
}

TEST(Comparison, OverThresholdCountsPixelsStrictlyAboveIt) {
  core::Image a = filled(4, 1, 0.5f, 0.5f, 0.5f), b = a;
  b.pixel(0, 0)[1] = 0.5f + 1.0f / 512;  // 0.5 of a 256th: below half an 8-bit step
  b.pixel(1, 0)[2] = 0.5f + 1.0f / 255;  // a whole step: above
  b.pixel(2, 0)[0] = 0.5f - 0.25f;       // above
  Metrics m = compare(a, b).metrics;
  EXPECT_EQ(m.overThreshold, kHalfStep);
  EXPECT_EQ(m.all.overThresholdPixels, 2);
  EXPECT_DOUBLE_EQ(m.toJson()["over_threshold_percent"].get<double>(), 50.0);
  m = compare(a, b, {.overThreshold = 0.1}).metrics;
  EXPECT_EQ(m.all.overThresholdPixels, 1);
  EXPECT_THROW(compare(a, b, {.overThreshold = -1.0}), core::InputError);
  EXPECT_THROW(compare(a, b, {.overThreshold = std::numeric_limits<double>::quiet_NaN()}),
               core::InputError);
}

TEST(Comparison, SignedFiguresSayWhichImageIsBrighter) {
  // Dyadic values, so every sum below is exact.
  core::Image a = filled(4, 1, 0.5f, 0.5f, 0.5f), b = a;
  for (int c = 0; c < 3; ++c) a.pixel(0, 0)[c] = 0.625f;  // A brighter by 1/8 in R, G, B
  b.pixel(1, 0)[0] = 0.75f;                               // B brighter by 1/4 in R
  a.pixel(3, 0)[1] = 0.875f;                              // A brighter by 3/8 in G
  const Comparison c = compare(a, b);
  const Figures& f = c.metrics.all;
  EXPECT_EQ(f.differingPixels, 3);
  EXPECT_EQ(f.aBrighterPixels, 2);
  ASSERT_TRUE(f.aBrighterShare().has_value());
  EXPECT_DOUBLE_EQ(*f.aBrighterShare(), 2.0 / 3.0);
  EXPECT_EQ(f.perChannel[0].meanSignedError, (0.125 - 0.25) / 4);
  EXPECT_EQ(f.perChannel[1].meanSignedError, (0.125 + 0.375) / 4);
  EXPECT_EQ(f.perChannel[2].meanSignedError, 0.125 / 4);
  EXPECT_EQ(f.meanSignedError, (3 * 0.125 - 0.25 + 0.375) / 12);
  // The error map keeps the sign of the largest channel difference.
  ASSERT_TRUE(c.errors.hasSignedErrors());
  EXPECT_EQ(c.errors.signedError(0), 0.125f);
  EXPECT_EQ(c.errors.signedError(1), -0.25f);
  EXPECT_EQ(c.errors.signedError(2), 0.0f);
  EXPECT_FALSE(std::signbit(c.errors.signedError(2)));
  EXPECT_EQ(c.errors.signedError(3), 0.375f);
  EXPECT_TRUE(compare(a, a).metrics.toJson()["a_brighter_share"].is_null());
}

// The signed error is kept as a sign bit beside |a - b|: +1 where A is non-finite, -1 where
// only B is, and the sign of the first channel with the largest difference on ties.
TEST(Comparison, SignedErrorOfNonFiniteAndTiedPixels) {
  core::Image a = filled(4, 1, 0.5f, 0.5f, 0.5f), b = a;
  a.pixel(0, 0)[1] = std::numeric_limits<float>::quiet_NaN();
  b.pixel(1, 0)[2] = std::numeric_limits<float>::infinity();
  a.pixel(2, 0)[0] = 0.25f;  // -0.25 in R, +0.25 in G: R comes first
  a.pixel(2, 0)[1] = 0.75f;
  b.pixel(3, 0)[2] = 0.5f + 0x1p-20f;  // a tiny negative error, exactly representable
  const ErrorMap m = compare(a, b, {.ssim = false}).errors;
  ASSERT_TRUE(m.hasSignedErrors());
  EXPECT_EQ(m.signedError(0), 1.0f);
  EXPECT_EQ(m.signedError(1), -1.0f);
  EXPECT_EQ(m.signedError(2), -0.25f);
  EXPECT_EQ(m.signedError(3), -0x1p-20f);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(std::fabs(m.signedError(i)), m.error[i]) << i;
}

TEST(Comparison, PerClassFiguresSayWhereTheirLargestErrorIs) {
  core::Image a = test::withIds(filled(5, 3, 0.5f, 0.5f, 0.5f), 1), b = a;
  b.primitive[1 * 5 + 2] = 2;  // (2, 1): another triangle, error 0.25 in B
  b.pixel(2, 1)[2] = 0.75f;
  b.pixel(4, 2)[1] = 0.625f;  // (4, 2): shading, 0.125 in G
  const DifferenceClasses d = compare(a, b).metrics.classes;
  EXPECT_EQ(d.visibility.pixels, 1);
  EXPECT_EQ(d.visibility.maxAbsError, 0.25);
  EXPECT_EQ(d.visibility.maxAbsErrorX, 2);
  EXPECT_EQ(d.visibility.maxAbsErrorY, 1);
  EXPECT_EQ(d.visibility.maxAbsErrorChannel, 2);
  EXPECT_EQ(d.shading.maxAbsErrorX, 4);
  EXPECT_EQ(d.shading.maxAbsErrorY, 2);
  EXPECT_EQ(d.shading.maxAbsErrorChannel, 1);
  EXPECT_EQ(d.coveredBoth.maxAbsError, 0.25);
  EXPECT_EQ(d.sameTriangle.maxAbsError, 0.125);
  EXPECT_EQ(d.sameTriangle.pixels, 14);
}

TEST(Comparison, MaskedPixelsAreLeftOutOfEveryFigure) {
  const auto [a, b0] = randomPair(40, 30, 3);
  core::Image b = b0;
  core::Image mask = filled(40, 30, 0, 0, 0);
  // A huge error in column 7, masked: no figure may see it.
  for (int y = 0; y < 30; ++y) {
    b.pixel(7, y)[0] = std::numeric_limits<float>::quiet_NaN();
    mask.pixel(7, y)[0] = 0.75f;
  }
  core::Image without = b0;  // the same pair with column 7 made equal
  for (int y = 0; y < 30; ++y)
    for (int c = 0; c < 4; ++c) without.pixel(7, y)[c] = a.pixel(7, y)[c];
  const Comparison masked = compare(a, b, {.ssim = false, .mask = &mask});
  const Metrics plain = compare(a, without, {.ssim = false}).metrics;
  const Metrics& m = masked.metrics;
  EXPECT_EQ(m.maskedPixels, 30);
  EXPECT_EQ(m.all.pixels, 40 * 30 - 30);
  EXPECT_EQ(m.all.nonFinite, 0);
  EXPECT_EQ(m.all.maxAbsError, plain.all.maxAbsError);
  EXPECT_NEAR(m.all.mse * m.all.pixels, plain.all.mse * plain.all.pixels, 1e-12);
  const DifferenceClasses& d = m.classes;
  EXPECT_EQ(d.coverage.pixels + d.visibility.pixels + d.shading.pixels + d.quantization.pixels +
                d.background.pixels + d.equal.pixels,
            m.all.pixels);
  for (int y = 0; y < 30; ++y)
    EXPECT_TRUE(masked.errors.flags[static_cast<std::size_t>(y) * 40 + 7] & ErrorMap::kMasked);
  EXPECT_FALSE(masked.errors.flags[0] & ErrorMap::kMasked);
  EXPECT_EQ(m.toJson()["masked_pixels"], 30);
}

TEST(Comparison, MaskedSsimIsTheMeanOfTheMapOverTheUnmaskedInterior) {
  const auto [a, b] = randomPair(40, 30, 9);
  core::Image mask = filled(40, 30, 0, 0, 0);
  for (int x = 0; x < 20; ++x) mask.pixel(x, 12)[0] = 1.0f;
  const SsimResult full = structuralSimilarityDetailed(a, b, {.map = true});
  double sum = 0.0;
  long n = 0;
  for (int y = 5; y < 25; ++y)
    for (int x = 5; x < 35; ++x)
      if (!(mask.pixel(x, y)[0] > 0.5f)) {
        sum += full.map[static_cast<std::size_t>(y) * 40 + x];
        ++n;
      }
  const Metrics m = compare(a, b, {.mask = &mask}).metrics;
  ASSERT_TRUE(m.ssim.has_value());
  EXPECT_NEAR(*m.ssim, sum / n, 1e-6);  // the map is float
  EXPECT_NE(*m.ssim, full.ssim);
}

TEST(Comparison, MaskOfAnotherSizeIsAnInputError) {
  const core::Image a = filled(8, 8, 0, 0, 0);
  const core::Image mask = filled(8, 7, 0, 0, 0);
  try {
    compare(a, a, {.mask = &mask});
    FAIL() << "no exception";
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "mask size differs: 8x7 vs the images' 8x8");
  }
}

TEST(Comparison, SsimCanBeSwitchedOff) {
  const auto [a, b] = randomPair(32, 32, 1);
  EXPECT_TRUE(compare(a, b).metrics.ssim.has_value());
  const Metrics m = compare(a, b, {.ssim = false}).metrics;
  EXPECT_FALSE(m.ssim.has_value());
  EXPECT_TRUE(m.toJson()["ssim"].is_null());
}

TEST(Comparison, ErrorMapFlagsFollowTheClassOfEachPixel) {
  const auto [a, b] = randomPair(50, 40, 13);
  const Comparison c = compare(a, b);
  const bool ids = hasTriangleIds(a, b);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 50; ++x) {
      const std::uint8_t f = c.errors.flags[static_cast<std::size_t>(y) * 50 + x];
      const PixelClass k = classifyPixel(a, b, x, y, ids);
      EXPECT_EQ((f & ErrorMap::kVisibility) != 0, k == PixelClass::Visibility);
      EXPECT_EQ((f & ErrorMap::kQuantization) != 0, k == PixelClass::Quantization);
      EXPECT_EQ((f & ErrorMap::kCoveredA) != 0, a.pixel(x, y)[3] > 0.5f);
    }
}

}  // namespace
}  // namespace phongdiff::compare
