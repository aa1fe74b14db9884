#include "phongdiff/compare/Heatmap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "TestImages.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/compare/Triptych.hpp"
#include "phongdiff/core/InputError.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::compare {
namespace {

// The colormap's own entry for level 0..255, straight from OpenCV (8-bit RGB).
cv::Vec3b magma(int level) {
  cv::Mat grey(1, 1, CV_8UC1, cv::Scalar(level)), colour;
  cv::applyColorMap(grey, colour, cv::COLORMAP_MAGMA);
  const cv::Vec3b bgr = colour.at<cv::Vec3b>(0, 0);
  return cv::Vec3b(bgr[2], bgr[1], bgr[0]);
}

// The output colour at the centre of map pixel (x, y).
cv::Vec3b at(const core::Image& heat, const HeatmapLayout& l, int x, int y) {
  const float* p = heat.pixel(x * l.zoom + l.zoom / 2, y * l.zoom + l.zoom / 2);
  cv::Vec3b c;
  for (int i = 0; i < 3; ++i) c[i] = static_cast<unsigned char>(std::lround(p[i] * 255.0f));
  return c;
}

cv::Vec3b rgb(const unsigned char (&c)[3]) {
  return cv::Vec3b(c[0], c[1], c[2]);
}

HeatmapOptions scale(bool log, std::optional<double> max = {}, std::optional<double> min = {}) {
  HeatmapOptions o;
  o.log = log;
  o.max = max;
  o.min = min;
  return o;
}

// A 10x10 map, all covered, with errors 0.001 * (x + y) and a maximum 0.08 at (7, 2).
ErrorMap ramp() {
  ErrorMap map;
  map.width = map.height = 10;
  map.error.resize(100);
  map.flags.assign(100, ErrorMap::kCoveredA | ErrorMap::kCoveredB);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x) map.error[y * 10 + x] = 0.001f * static_cast<float>(x + y);
  map.error[2 * 10 + 7] = 0.08f;
  return map;
}

TEST(Heatmap, LayoutZoomsSmallImagesAndAddsThePanel) {
  const HeatmapLayout small = heatmapLayout(10, 10);
  EXPECT_EQ(small.zoom, 25);
  EXPECT_EQ(small.width, 250 + kHeatmapPanelWidth);
  EXPECT_EQ(small.height, kHeatmapMinHeight);
  const HeatmapLayout big = heatmapLayout(512, 512);
  EXPECT_EQ(big.zoom, 1);
  EXPECT_EQ(big.width, 512 + kHeatmapPanelWidth);
  EXPECT_EQ(big.height, 512);
}

TEST(Heatmap, WritesPngOfLayoutSizeWithMaxErrorInTopColour) {
  phongdiff::test::TempDir dir;
  const ErrorMap map = ramp();
  writeHeatmap(dir.file("h.png"), map, scale(false));
  const core::Image heat = readImage(dir.file("h.png"));
  const HeatmapLayout l = heatmapLayout(10, 10);
  ASSERT_EQ(heat.width, l.width);
  ASSERT_EQ(heat.height, l.height);
  EXPECT_EQ(at(heat, l, 7, 2), magma(255));
  EXPECT_EQ(at(heat, l, 0, 0), magma(0));  // zero error, covered: bottom colour
  // Linear: 0.009 / 0.08 of full scale.
  EXPECT_EQ(at(heat, l, 4, 5), magma(static_cast<int>(std::lround(0.009f / 0.08f * 255.0f))));
}

TEST(Heatmap, DefaultScaleIsLogFromSmallestToLargestError) {
  const core::Image heat = renderHeatmap(ramp());
  const HeatmapLayout l = heatmapLayout(10, 10);
  // lo = 0.001 (smallest error > 0), full = 0.08: 0.008 sits at log10(8) / log10(80).
  EXPECT_EQ(at(heat, l, 3, 5), magma(121));
  EXPECT_EQ(at(heat, l, 1, 0), magma(0));  // 0.001 = lo
  EXPECT_EQ(at(heat, l, 7, 2), magma(255));
}

TEST(Heatmap, LargestErrorIsCircledOutsideItsPixel) {
  const core::Image heat = renderHeatmap(ramp());
  const HeatmapLayout l = heatmapLayout(10, 10);
  const int cx = 7 * l.zoom + l.zoom / 2, cy = 2 * l.zoom + l.zoom / 2;
  const int radius = markRadius(l.zoom);
  for (auto [dx, dy] : {std::pair{radius, 0}, {-radius, 0}, {0, radius}, {0, -radius}}) {
    const float* p = heat.pixel(cx + dx, cy + dy);
    EXPECT_GT(std::min({p[0], p[1], p[2]}), 0.95f) << dx << "," << dy;  // white ring
  }
  EXPECT_EQ(at(heat, l, 7, 2), magma(255));  // the pixel itself keeps its colour
}

TEST(Heatmap, MarksMismatchUncoveredAndNonFinitePixels) {
  ErrorMap map = ramp();
  map.flags[1] = ErrorMap::kCoveredA;  // (1, 0): covered in a only
  map.flags[2] = 0;                    // (2, 0): uncovered in both
  map.error[2] = 0.0f;
  map.flags[3] = ErrorMap::kCoveredA | ErrorMap::kCoveredB | ErrorMap::kNonFinite;
  map.error[3] = 1.0f;
  map.flags[4] = 0;  // (4, 0): uncovered in both but the backgrounds differ: still coloured
  const core::Image heat = renderHeatmap(map, scale(false));
  const HeatmapLayout l = heatmapLayout(10, 10);
  EXPECT_EQ(at(heat, l, 1, 0), rgb(kMismatchColour));
  EXPECT_EQ(at(heat, l, 2, 0), rgb(kUncoveredColour));
  EXPECT_EQ(at(heat, l, 3, 0), rgb(kNonFiniteColour));
  // The marked NaN pixel's error 1 does not set the full scale: 0.08 at (7, 2) does.
  EXPECT_EQ(at(heat, l, 4, 0), magma(static_cast<int>(std::lround(0.004f / 0.08f * 255.0f))));
  EXPECT_EQ(at(heat, l, 7, 2), magma(255));
}

// 5x2 on triangle 7: (0,0) coverage, (1,0) visibility (R + 0.25), (2,0) shading
// (G + 0.125), (3,0) quantization (B + 2^-10), (4,0) NaN in b, (0,1) equal,
// (1,1) uncovered in both, the rest equal.
std::pair<core::Image, core::Image> classPair() {
  core::Image a = test::filled(5, 2, 0.5f, 0.5f, 0.5f, 1.0f);
  float* p = a.pixel(1, 1);
  p[0] = p[1] = p[2] = 1.0f;
  p[3] = 0.0f;
  a = test::withIds(a, 7);
  core::Image b = a;
  b.pixel(0, 0)[3] = 0.0f;
  b.primitive[0] = -1;
  b.pixel(1, 0)[0] = 0.75f;
  b.primitive[1] = 8;
  b.pixel(2, 0)[1] = 0.625f;
  b.pixel(3, 0)[2] = 0.5f + 0.0009765625f;
  b.pixel(4, 0)[0] = std::numeric_limits<float>::quiet_NaN();
  return {a, b};
}

TEST(Heatmap, EachDifferenceClassHasItsColour) {
  const auto [a, b] = classPair();
  const ErrorMap map = errorMap(a, b);
  EXPECT_TRUE(map.ids);
  EXPECT_TRUE(map.flags[1] & ErrorMap::kVisibility);
  EXPECT_TRUE(map.flags[3] & ErrorMap::kQuantization);
  const core::Image heat = renderHeatmap(map);
  const HeatmapLayout l = heatmapLayout(5, 2);
  EXPECT_EQ(at(heat, l, 0, 0), rgb(kMismatchColour));
  EXPECT_EQ(at(heat, l, 1, 0), rgb(kVisibilityColour));
  EXPECT_EQ(at(heat, l, 2, 0), magma(255));  // the only colormapped error: full scale
  // log10(2^-10 / 1e-7) / log10((0.5 / 255) / 1e-7) = 0.9295 of the grey ramp 64..128.
  EXPECT_EQ(at(heat, l, 3, 0), cv::Vec3b(123, 123, 123));
  EXPECT_EQ(at(heat, l, 4, 0), rgb(kNonFiniteColour));
  EXPECT_EQ(at(heat, l, 0, 1), magma(0));  // covered in both, equal
  EXPECT_EQ(at(heat, l, 1, 1), rgb(kUncoveredColour));
}

TEST(Heatmap, ClassColoursAreDistinctAndOutsideTheColormap) {
  // Coverage, visibility, NaN/Inf must not be read as an error level; uncovered
  // (dark grey, near magma's dark end on purpose) only has to differ from the rest.
  const cv::Vec3b marks[] = {rgb(kMismatchColour), rgb(kVisibilityColour), rgb(kNonFiniteColour),
                             rgb(kUncoveredColour)};
  auto distance = [](const cv::Vec3b& x, const cv::Vec3b& y) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d += std::abs(int(x[c]) - int(y[c]));
    return d;
  };
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) EXPECT_GT(distance(marks[i], marks[j]), 60) << i << " " << j;
    for (int level = 0; i < 3 && level < 256; ++level)
      EXPECT_GT(distance(marks[i], magma(level)), 60) << i << " vs magma " << level;
    for (int g = kQuantizationGrey[0]; g <= kQuantizationGrey[1]; ++g)
      EXPECT_GT(distance(marks[i], cv::Vec3b(g, g, g)), 60) << i << " vs grey " << g;
  }
}

TEST(Heatmap, QuantizationGreyIsALogRampBelowHalfAStep) {
  EXPECT_EQ(quantizationGrey(1e-9), kQuantizationGrey[0]);
  EXPECT_EQ(quantizationGrey(kQuantizationLow), kQuantizationGrey[0]);
  EXPECT_EQ(quantizationGrey(kHalfStep), kQuantizationGrey[1]);
  // Half way in log: sqrt(1e-7 x 0.5 / 255) = 1.4003e-5 -> 64 + 32.
  EXPECT_EQ(quantizationGrey(std::sqrt(kQuantizationLow * kHalfStep)), 96);
}

TEST(Heatmap, WithoutIdsAVisibilityPixelIsColouredByItsError) {
  auto [a, b] = classPair();
  b.primitive.clear();
  const ErrorMap map = errorMap(a, b);
  EXPECT_FALSE(map.ids);
  EXPECT_FALSE(map.flags[1] & ErrorMap::kVisibility);
  const core::Image heat = renderHeatmap(map);
  const HeatmapLayout l = heatmapLayout(5, 2);
  // Colormapped now: 0.25 at (1,0) is the full scale, 0.125 at (2,0) the log bottom.
  EXPECT_EQ(at(heat, l, 1, 0), magma(255));
  EXPECT_EQ(at(heat, l, 2, 0), magma(0));
}

TEST(Heatmap, WithOnlyQuantizationTheRingCirclesTheLargestOne) {
  core::Image a = test::withIds(test::filled(10, 10, 0.5f, 0.5f, 0.5f), 0);
  core::Image b = a;
  b.pixel(2, 3)[0] = 0.5f + std::ldexp(1.0f, -14);
  b.pixel(6, 8)[1] = 0.5f + std::ldexp(1.0f, -10);  // the largest
  const core::Image heat = renderHeatmap(errorMap(a, b));
  const HeatmapLayout l = heatmapLayout(10, 10);
  const int radius = markRadius(l.zoom);
  const float* p = heat.pixel(6 * l.zoom + l.zoom / 2 + radius, 8 * l.zoom + l.zoom / 2);
  EXPECT_GT(std::min({p[0], p[1], p[2]}), 0.95f);  // white ring
  const unsigned char g = quantizationGrey(std::ldexp(1.0, -10));
  EXPECT_EQ(at(heat, l, 6, 8), cv::Vec3b(g, g, g));
}

TEST(Heatmap, FixedFullScaleSaturatesAboveIt) {
  const ErrorMap map = ramp();
  const core::Image heat = renderHeatmap(map, scale(false, 0.01));
  const HeatmapLayout l = heatmapLayout(10, 10);
  EXPECT_EQ(at(heat, l, 7, 2), magma(255));  // 0.08 > 0.01
  EXPECT_EQ(at(heat, l, 9, 9), magma(255));  // 0.018 > 0.01
  EXPECT_EQ(at(heat, l, 1, 1), magma(51));   // 0.002 = 0.2 of full scale
}

TEST(Heatmap, LogScaleMapsDecadesEvenly) {
  ErrorMap map = ramp();
  map.error[0] = 1e-6f;  // (0, 0): bottom
  map.error[1] = 1e-5f;  // (1, 0): one decade of four up
  map.error[2] = 1e-3f;  // (2, 0): three decades up
  map.error[3] = 1e-7f;  // (3, 0): below the bottom
  map.error[4] = 1e-2f;  // (4, 0): top
  const core::Image heat = renderHeatmap(map, scale(true, 1e-2, 1e-6));
  const HeatmapLayout l = heatmapLayout(10, 10);
  EXPECT_EQ(at(heat, l, 0, 0), magma(0));
  EXPECT_EQ(at(heat, l, 1, 0), magma(64));   // 0.25 * 255 = 63.75
  EXPECT_EQ(at(heat, l, 2, 0), magma(191));  // 0.75 * 255 = 191.25
  EXPECT_EQ(at(heat, l, 3, 0), magma(0));
  EXPECT_EQ(at(heat, l, 4, 0), magma(255));
}

TEST(Heatmap, IdenticalImagesGiveABottomColourMap) {
  const core::Image a = test::filled(6, 4, 0.3f, 0.3f, 0.3f);
  const core::Image heat = renderHeatmap(errorMap(a, a));
  const HeatmapLayout l = heatmapLayout(6, 4);
  EXPECT_EQ(at(heat, l, 5, 3), magma(0));
}

TEST(Heatmap, MapWithoutFlagsMarksNothing) {
  ErrorMap map = ramp();
  map.flags.clear();
  const core::Image heat = renderHeatmap(map);
  const HeatmapLayout l = heatmapLayout(10, 10);
  EXPECT_EQ(at(heat, l, 7, 2), magma(255));
  EXPECT_EQ(at(heat, l, 0, 0), magma(0));
  map.error.pop_back();
  EXPECT_THROW(renderHeatmap(map), std::invalid_argument);
}

TEST(ErrorMap, IsMaxOverChannelsWithCoverageFlags) {
  core::Image a = test::filled(3, 2, 0.5f, 0.5f, 0.5f, 1.0f);
  core::Image b = a;
  b.pixel(1, 0)[0] = 0.75f;
  b.pixel(1, 0)[2] = 0.125f;
  b.pixel(2, 1)[3] = 0.0f;
  b.pixel(0, 1)[1] = std::numeric_limits<float>::quiet_NaN();
  const ErrorMap map = errorMap(a, b);
  EXPECT_EQ(map.error[1], 0.375f);
  EXPECT_EQ(map.flags[1], ErrorMap::kCoveredA | ErrorMap::kCoveredB);
  EXPECT_EQ(map.flags[5], ErrorMap::kCoveredA);
  EXPECT_EQ(map.error[3], 1.0f);
  EXPECT_TRUE(map.flags[3] & ErrorMap::kNonFinite);
  EXPECT_EQ(map.maxError(), 1.0f);
  EXPECT_THROW(errorMap(a, test::filled(2, 3, 0, 0, 0)), core::InputError);
}

TEST(Triptych, ShowsBothImagesAndTheHeatmapSideBySide) {
  phongdiff::test::TempDir dir;
  const core::Image a = test::filled(10, 10, 1.0f, 0.0f, 0.0f);
  const core::Image b = test::filled(10, 10, 0.0f, 0.0f, 1.0f);
  const ErrorMap map = errorMap(a, b);
  writeTriptych(dir.file("t.png"), a, b, map, {"software", "gl", "|diff|"});
  const core::Image t = readImage(dir.file("t.png"));
  const HeatmapLayout l = heatmapLayout(10, 10);
  EXPECT_GT(t.width, 2 * l.mapWidth + l.width);
  EXPECT_GT(t.height, l.height);
  // Somewhere in the first panel is pure red, in the second pure blue.
  auto has = [&](float r, float g, float bl, int x0, int x1) {
    for (int y = 0; y < t.height; ++y)
      for (int x = x0; x < x1; ++x) {
        const float* p = t.pixel(x, y);
        if (p[0] == r && p[1] == g && p[2] == bl) return true;
      }
    return false;
  };
  EXPECT_TRUE(has(1, 0, 0, 0, t.width / 3));
  EXPECT_FALSE(has(1, 0, 0, l.mapWidth + 20, t.width));
  EXPECT_TRUE(has(0, 0, 1, l.mapWidth, 2 * l.mapWidth + 30));
  EXPECT_THROW(writeTriptych(dir.file("u.png"), a, test::filled(5, 5, 0, 0, 0), map),
               core::InputError);
}

}  // namespace
}  // namespace phongdiff::compare
