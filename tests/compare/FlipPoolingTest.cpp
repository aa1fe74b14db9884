// ꟻLIP's pooled figures, as the reference tool pools a map (docs/flip.md, "Figures").
#include <gtest/gtest.h>

#include "FlipPooling.hpp"
#include "FlipSrgb.hpp"
#include "TestImages.hpp"

namespace phongdiff::compare {
namespace {

FlipFigures pooled(std::vector<float> values, const core::Image* mask = nullptr) {
  FlipMap map{static_cast<int>(values.size()), 1, std::move(values)};
  FlipFigures f;
  poolFlipMap(map, f, mask);
  return f;
}

// Weighted by their own value: 0.4, 0.1, 0.3, 0.2 sorted are 0.1 0.2 0.3 0.4, running sums
// 0.1 0.3 0.6 1.0 of the total 1.0; the first above 0.25 is 0.2 (Q1), above 0.5 is 0.3
// (median), above 0.75 is 0.4 (Q3). Unweighted, the median would be 0.2 or 0.3.
TEST(FlipPooling, WeightedPercentilesOfAHandMadeMap) {
  const FlipFigures f = pooled({0.4f, 0.1f, 0.3f, 0.2f});
  EXPECT_NEAR(f.mean, 0.25, 1e-7);
  EXPECT_FLOAT_EQ(f.weightedQ1, 0.2f);
  EXPECT_FLOAT_EQ(f.weightedMedian, 0.3f);
  EXPECT_FLOAT_EQ(f.weightedQ3, 0.4f);
  EXPECT_FLOAT_EQ(f.min, 0.1f);
  EXPECT_FLOAT_EQ(f.max, 0.4f);
}

// A large weight dominates: 0.7 is more than half of the total 1.0, though only one pixel in
// four has it; the three 0.1s reach the first quartile (0.3 > 0.25).
TEST(FlipPooling, OneLargeErrorIsTheWeightedMedian) {
  const FlipFigures f = pooled({0.1f, 0.7f, 0.1f, 0.1f});
  EXPECT_FLOAT_EQ(f.weightedMedian, 0.7f);
  EXPECT_FLOAT_EQ(f.weightedQ3, 0.7f);
  EXPECT_FLOAT_EQ(f.weightedQ1, 0.1f);
}

// Buckets of 0.01: 0 and 0.005 in the first, 0.01 in the second, 0.995 and 1 in the last.
TEST(FlipPooling, HistogramBuckets) {
  const FlipFigures f = pooled({0.0f, 0.005f, 0.0100001f, 0.5f, 0.995f, 1.0f});
  EXPECT_EQ(f.histogram[0], 2);
  EXPECT_EQ(f.histogram[1], 1);
  EXPECT_EQ(f.histogram[50], 1);
  EXPECT_EQ(f.histogram[99], 2);
  long total = 0;
  for (long n : f.histogram) total += n;
  EXPECT_EQ(total, 6);
}

// The mean is summed in float in row order as the reference sums it: adding 0.1 to a sum of
// 2^24 x 0.5 ... is below half an ulp, so a float sum of many values falls behind the exact
// mean. 2^25 values would take too long; a few large ones show the same rounding.
TEST(FlipPooling, MeanIsTheReferencesFloatSum) {
  std::vector<float> v(1 << 20, 0.7f);
  v.push_back(0.3f);
  float sum = 0.0f;
  for (float x : v) sum += x;
  EXPECT_EQ(pooled(v).mean, static_cast<double>(sum / static_cast<float>(v.size())));
}

TEST(FlipPooling, MaskedPixelsAreLeftOut) {
  core::Image mask = test::filled(4, 1, 0, 0, 0);
  mask.pixel(3, 0)[0] = 1.0f;  // leave out the 0.9
  const FlipFigures f = pooled({0.1f, 0.2f, 0.3f, 0.9f}, &mask);
  EXPECT_NEAR(f.mean, 0.2, 1e-7);
  EXPECT_FLOAT_EQ(f.max, 0.3f);
}

TEST(FlipSrgb, SamplesDecodeAsTheReferenceDecodesThem) {
  EXPECT_EQ(srgb8ToLinear(0.0f), 0.0f);
  EXPECT_EQ(srgb8ToLinear(1.0f), 1.0f);
  EXPECT_NEAR(srgb8ToLinear(128 / 255.0f), 0.215861, 1e-6);
  EXPECT_NEAR(srgb8ToLinear(10 / 255.0f), 10 / 255.0 / 12.92, 1e-7);  // the linear toe
  // A 16-bit sample keeps its high byte: 0x80ff is 128, whatever its low byte.
  EXPECT_EQ(srgb16ToLinear(0x80ff / 65535.0f), srgb8ToLinear(128 / 255.0f));
  EXPECT_EQ(srgb16ToLinear(0x8000 / 65535.0f), srgb8ToLinear(128 / 255.0f));
}

}  // namespace
}  // namespace phongdiff::compare
