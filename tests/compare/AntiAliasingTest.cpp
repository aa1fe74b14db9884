// The anti-aliasing test (AntiAliasing.hpp) on hand-made edges: a one-pixel ramp between two
// flat regions is anti-aliased and left out of the over-threshold count with ignoreAa; a real
// difference (a changed flat region, a lone dot) is not.
#include "phongdiff/compare/AntiAliasing.hpp"

#include <gtest/gtest.h>

#include "phongdiff/compare/ByteImage.hpp"
#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/Heatmap.hpp"

namespace phongdiff::compare {
namespace {

// 12x8 grey, opaque: columns x < edge black, x > edge white, column `edge` grey `ramp`.
ByteImage edgeImage(int edge, std::uint8_t ramp) {
  ByteImage im{12, 8, std::vector<std::uint8_t>(12 * 8 * 4, 255)};
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 12; ++x) {
      std::uint8_t* p = &im.rgba[(static_cast<std::size_t>(y) * 12 + x) * 4];
      const std::uint8_t v = x < edge ? 0 : x > edge ? 255 : ramp;
      p[0] = p[1] = p[2] = v;
    }
  return im;
}

TEST(AntiAliasing, OnePixelRampBetweenFlatRegionsIsAntiAliased) {
  const ByteImage a = edgeImage(5, 128);
  const ByteImage b = edgeImage(5, 96);  // the same edge, another coverage estimate
  // Darker neighbours on the left, brighter on the right, each side flat in both images.
  EXPECT_TRUE(isAntiAliased(a, b, 5, 3));
  EXPECT_TRUE(isAntiAliased(b, a, 5, 3));
  EXPECT_TRUE(isAntiAliased(toImage(a), toImage(b), 5, 3));
  // Inside a flat region: 3 or more equal neighbours.
  EXPECT_FALSE(isAntiAliased(a, b, 2, 3));
  EXPECT_FALSE(isAntiAliased(a, b, 9, 3));
}

TEST(AntiAliasing, ALoneDotIsNotAntiAliased) {
  ByteImage a = edgeImage(5, 128), b = a;
  // A bright dot in the black region of B: only brighter-or-equal... it has no brighter
  // neighbour, and in A the pixel has 8 equal neighbours.
  b.rgba[(3 * 12 + 2) * 4] = b.rgba[(3 * 12 + 2) * 4 + 1] = b.rgba[(3 * 12 + 2) * 4 + 2] = 200;
  EXPECT_FALSE(isAntiAliased(a, b, 2, 3));
  EXPECT_FALSE(isAntiAliased(b, a, 2, 3));
}

TEST(AntiAliasing, IgnoreAaLeavesTheRampOutAndCountsItButKeepsARealDifference) {
  const ByteImage a = edgeImage(5, 128);
  ByteImage b = edgeImage(5, 96);
  // A real difference as well: the white region's pixel (9, 3) turned grey in B.
  std::uint8_t* p = &b.rgba[(3 * 12 + 9) * 4];
  p[0] = p[1] = p[2] = 60;
  const Comparison plain = compare(a, b, {.ssim = false});
  const Comparison aa = compare(a, b, {.ssim = false, .ignoreAa = true});
  EXPECT_EQ(plain.metrics.all.overThresholdPixels, 8 + 1);  // the ramp column and the dot
  EXPECT_EQ(aa.metrics.all.overThresholdPixels, 1);         // the dot only
  EXPECT_EQ(aa.metrics.antiAliasedPixels, 8);
  EXPECT_EQ(plain.metrics.antiAliasedPixels, 0);
  // Every other figure is the same: only the counts change.
  EXPECT_EQ(aa.metrics.all.mse, plain.metrics.all.mse);
  EXPECT_EQ(aa.errors.flags[3 * 12 + 5] & ErrorMap::kAntiAliased, ErrorMap::kAntiAliased);
  EXPECT_EQ(aa.errors.flags[3 * 12 + 9] & ErrorMap::kAntiAliased, 0);
  EXPECT_EQ(aa.toJson()["anti_aliased_pixels"], 8);
  EXPECT_FALSE(plain.toJson().contains("anti_aliased_pixels"));
  // The float images give the same.
  const Comparison floats = compare(toImage(a), toImage(b), {.ssim = false, .ignoreAa = true});
  EXPECT_EQ(floats.toJson(), aa.toJson());
}

TEST(AntiAliasing, HeatmapDrawsAntiAliasedPixelsYellow) {
  const ByteImage a = edgeImage(5, 128), b = edgeImage(5, 96);
  const Comparison aa = compare(a, b, {.ssim = false, .ignoreAa = true});
  const HeatmapLayout l = heatmapLayout(12, 8);
  HeatmapOptions options;
  options.marks = 0;
  const core::Image picture = renderHeatmap(aa.errors, options);
  const float* px = picture.pixel(5 * l.zoom + l.zoom / 2, 3 * l.zoom + l.zoom / 2);
  EXPECT_EQ(px[0], 1.0f);
  EXPECT_EQ(px[1], 1.0f);
  EXPECT_EQ(px[2], 0.0f);
}

}  // namespace
}  // namespace phongdiff::compare
