#include "phongdiff/compare/SignedHeatmap.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "PictureTestSupport.hpp"
#include "TestImages.hpp"

namespace phongdiff::compare {
namespace {

using test::mapColour;

::testing::AssertionResult near(const Rgb8& got, const Rgb8& want) {
  if (std::abs(got.r - want.r) <= 1 && std::abs(got.g - want.g) <= 1 &&
      std::abs(got.b - want.b) <= 1)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "(" << int(got.r) << ", " << int(got.g) << ", " << int(got.b) << ") vs (" << int(want.r)
         << ", " << int(want.g) << ", " << int(want.b) << ")";
}

HeatmapOptions linear() {
  HeatmapOptions o;
  o.log = false;
  o.marks = 0;
  return o;
}

TEST(SignedHeatmap, DivergingColoursAreColorBrewerRdBu) {
  EXPECT_EQ(divergingColour(0.0), (Rgb8{0xf7, 0xf7, 0xf7}));   // neutral: near white
  EXPECT_EQ(divergingColour(1.0), (Rgb8{0x67, 0x00, 0x1f}));   // A brighter: dark red
  EXPECT_EQ(divergingColour(-1.0), (Rgb8{0x05, 0x30, 0x61}));  // B brighter: dark blue
  EXPECT_EQ(divergingColour(0.6), (Rgb8{0xd6, 0x60, 0x4d}));   // a class colour itself
  // Half way between #d6604d (0.6) and #f4a582 (0.4): (229, 130.5, 103.5) rounded up.
  EXPECT_EQ(divergingColour(0.5), (Rgb8{229, 131, 104}));
  // Half way between #92c5de (-0.4) and #4393c3 (-0.6): (106.5, 172, 208.5).
  EXPECT_EQ(divergingColour(-0.5), (Rgb8{107, 172, 209}));
  EXPECT_EQ(divergingColour(5.0), divergingColour(1.0));
  EXPECT_EQ(divergingColour(-5.0), divergingColour(-1.0));
  // Red side red, blue side blue all the way.
  for (double t = 0.1; t <= 1.0; t += 0.1) {
    const Rgb8 red = divergingColour(t), blue = divergingColour(-t);
    EXPECT_GT(red.r, red.b) << t;
    EXPECT_GT(blue.b, blue.r) << t;
  }
}

// 6x1, grey 0.5 everywhere in A; in B: (0) equal, (1) R - 0.2 (A brighter), (2) G + 0.1
// (B brighter), (3) not covered and white (error 0.5, coverage), (4) NaN, (5) equal.
std::pair<core::Image, core::Image> signedPair() {
  const core::Image a = test::filled(6, 1, 0.5f, 0.5f, 0.5f);
  core::Image b = a;
  b.pixel(1, 0)[0] = 0.3f;
  b.pixel(2, 0)[1] = 0.6f;
  float* p = b.pixel(3, 0);
  p[0] = p[1] = p[2] = 1.0f;
  p[3] = 0.0f;
  b.pixel(4, 0)[1] = std::numeric_limits<float>::quiet_NaN();
  return {a, b};
}

TEST(SignedHeatmap, RedWhereAIsBrighterBlueWhereBIsWhiteWhereEqual) {
  const auto [a, b] = signedPair();
  const ErrorMap map = errorMap(a, b);
  const core::Image heat = renderSignedHeatmap(map, linear());
  const HeatmapLayout l = heatmapLayout(6, 1);
  ASSERT_EQ(heat.width, l.width);
  ASSERT_EQ(heat.height, l.height);
  // Range: +-0.2, the largest |a - b| of the finite pixels covered in both; the
  // coverage pixel's 0.5 does not count (it has its own colour).
  EXPECT_EQ(mapColour(heat, l, 0, 0), divergingColour(0.0));
  EXPECT_TRUE(near(mapColour(heat, l, 1, 0), divergingColour(1.0)));
  EXPECT_TRUE(near(mapColour(heat, l, 2, 0), divergingColour(-0.5)));  // -0.1 of +-0.2
  EXPECT_EQ(mapColour(heat, l, 3, 0), test::rgb8(kMismatchColour));
  EXPECT_EQ(mapColour(heat, l, 4, 0), test::rgb8(kSignedNonFiniteColour));
  EXPECT_EQ(mapColour(heat, l, 5, 0), divergingColour(0.0));
}

TEST(SignedHeatmap, ScaleBarRunsFromBlueThroughWhiteToRed) {
  const auto [a, b] = signedPair();
  const core::Image heat = renderSignedHeatmap(errorMap(a, b), linear());
  const HeatmapLayout l = heatmapLayout(6, 1);
  // The bar as SignedHeatmap.cpp draws it: x from map_width + 16, 22 wide; top 92 (below
  // the title, range and colour lines), bottom height - 102 (above the legend).
  const int x = l.mapWidth + 27, top = 92, bottom = l.height - 102;
  EXPECT_TRUE(near(test::colourAt(heat, x, top), divergingColour(1.0)));
  EXPECT_TRUE(near(test::colourAt(heat, x, bottom), divergingColour(-1.0)));
  EXPECT_TRUE(near(test::colourAt(heat, x, (top + bottom) / 2), divergingColour(0.0)));
}

TEST(SignedHeatmap, LogScaleIsSymmetricWithANeutralFloor) {
  ErrorMap map;
  map.width = 4;
  map.height = 1;
  map.signedErrors = {1e-2f, -1e-3f, 1e-7f, -1e-2f};
  map.error = {1e-2f, 1e-3f, 1e-7f, 1e-2f};
  map.flags.assign(4, ErrorMap::kCoveredA | ErrorMap::kCoveredB);
  HeatmapOptions o;
  o.marks = 0;
  o.min = 1e-6;  // four decades up to the range 1e-2
  const core::Image heat = renderSignedHeatmap(map, o);
  const HeatmapLayout l = heatmapLayout(4, 1);
  EXPECT_TRUE(near(mapColour(heat, l, 0, 0), divergingColour(1.0)));
  EXPECT_TRUE(near(mapColour(heat, l, 1, 0), divergingColour(-0.75)));  // 3 decades of 4
  EXPECT_EQ(mapColour(heat, l, 2, 0), divergingColour(0.0));            // below the floor
  EXPECT_TRUE(near(mapColour(heat, l, 3, 0), divergingColour(-1.0)));
}

TEST(SignedHeatmap, FixedRangeSaturatesAndUncoveredIsDark) {
  auto [a, b] = signedPair();
  float* p = a.pixel(5, 0);
  p[3] = 0.0f;  // (5): background in both, equal
  b.pixel(5, 0)[3] = 0.0f;
  HeatmapOptions o = linear();
  o.max = 0.1;
  const HeatmapLayout l = heatmapLayout(6, 1);
  const core::Image heat = renderSignedHeatmap(errorMap(a, b), o);
  EXPECT_TRUE(near(mapColour(heat, l, 1, 0), divergingColour(1.0)));   // +0.2 > 0.1
  EXPECT_TRUE(near(mapColour(heat, l, 2, 0), divergingColour(-1.0)));  // -0.1 = -full
  EXPECT_EQ(mapColour(heat, l, 5, 0), test::rgb8(kUncoveredColour));
}

TEST(SignedHeatmap, NeedsTheSignedErrors) {
  const auto [a, b] = signedPair();
  ErrorMap map = errorMap(a, b);
  map.signedErrors.clear();
  map.signs = false;  // neither the errors nor the sign bits
  EXPECT_THROW(renderSignedHeatmap(map), std::invalid_argument);
}

}  // namespace
}  // namespace phongdiff::compare
