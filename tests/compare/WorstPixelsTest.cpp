#include "phongdiff/compare/WorstPixels.hpp"

#include <gtest/gtest.h>

#include <random>

#include "PictureTestSupport.hpp"
#include "TestImages.hpp"
#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/Heatmap.hpp"
#include "phongdiff/compare/Triptych.hpp"

namespace phongdiff::compare {
namespace {

constexpr std::uint8_t kBoth = ErrorMap::kCoveredA | ErrorMap::kCoveredB;

// The largest error covered in both, first in row-major order: worked out by walking.
MarkedPixel largestInBoth(const ErrorMap& map) {
  MarkedPixel best;
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * map.width + x;
      if ((map.flags[i] & kBoth) == kBoth && map.error[i] > best.error) best = {x, y, map.error[i]};
    }
  return best;
}

// 20x20, all covered in A; B lacks (3, 4) and is white there (error 0.5, coverage); the
// shading errors: 0.25 at (15, 12), 0.125 at (2, 17), 0.2 at (16, 12) beside the first.
std::pair<core::Image, core::Image> coverageBeatsShading() {
  const core::Image a = test::filled(20, 20, 0.5f, 0.5f, 0.5f);
  core::Image b = a;
  float* p = b.pixel(3, 4);
  p[0] = p[1] = p[2] = 1.0f;
  p[3] = 0.0f;
  b.pixel(15, 12)[1] = 0.75f;
  b.pixel(2, 17)[2] = 0.375f;
  b.pixel(16, 12)[0] = 0.3f;
  return {a, b};
}

TEST(WorstPixels, FirstIsTheLargestErrorCoveredInBothNotTheCoverageMismatch) {
  const auto [a, b] = coverageBeatsShading();
  const Comparison c = compare(a, b);
  // The all-pixel maximum is the coverage pixel ...
  EXPECT_EQ(c.metrics.all.maxAbsErrorX, 3);
  EXPECT_EQ(c.metrics.all.maxAbsErrorY, 4);
  // ... the mark is the shading error, as the classes' headline says.
  const std::vector<MarkedPixel> worst = worstPixels(c.errors);
  ASSERT_EQ(worst.size(), 2u);  // (16, 12) lies within the spacing of (15, 12)
  EXPECT_EQ(worst[0].x, 15);
  EXPECT_EQ(worst[0].y, 12);
  EXPECT_EQ(worst[0].error, 0.25f);
  EXPECT_EQ(worst[0].x, c.metrics.classes.shading.maxAbsErrorX);
  EXPECT_EQ(worst[0].y, c.metrics.classes.shading.maxAbsErrorY);
  EXPECT_EQ(worst[1].x, 2);
  EXPECT_EQ(worst[1].y, 17);
  // Without spacing the neighbour is the second.
  const std::vector<MarkedPixel> close = worstPixels(c.errors, 5, 0);
  ASSERT_EQ(close.size(), 3u);
  EXPECT_EQ(close[1].x, 16);
  EXPECT_EQ(close[2].x, 2);
}

TEST(WorstPixels, MarkedPixelEqualsTheMaxErrorCoveredInBothOnRandomMaps) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> flag(0, 3);
  std::uniform_int_distribution<int> level(0, 40);  // few levels: many ties
  for (int round = 0; round < 200; ++round) {
    ErrorMap map;
    map.width = 1 + round % 17;
    map.height = 1 + round % 11;
    const std::size_t n = static_cast<std::size_t>(map.width) * map.height;
    for (std::size_t i = 0; i < n; ++i) {
      map.flags.push_back(static_cast<std::uint8_t>(flag(rng)));
      map.error.push_back(static_cast<float>(level(rng)) / 40.0f);
    }
    const MarkedPixel want = largestInBoth(map);
    const std::vector<MarkedPixel> got = worstPixels(map);
    if (want.x < 0) {
      EXPECT_TRUE(got.empty());
      continue;
    }
    ASSERT_FALSE(got.empty());
    EXPECT_EQ(got[0].x, want.x) << round;
    EXPECT_EQ(got[0].y, want.y) << round;
    for (std::size_t k = 1; k < got.size(); ++k) EXPECT_LE(got[k].error, got[k - 1].error);
  }
}

// The greedy picks by their definition, one row-major walk per pick.
std::vector<MarkedPixel> greedyPicks(const ErrorMap& map, int n, int spacing) {
  std::vector<MarkedPixel> picks;
  for (int k = 0; k < n; ++k) {
    MarkedPixel best;
    for (int y = 0; y < map.height; ++y)
      for (int x = 0; x < map.width; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * map.width + x;
        if ((map.flags[i] & kBoth) != kBoth || !(map.error[i] > best.error)) continue;
        bool apart = true;
        for (const MarkedPixel& p : picks)
          apart = apart && (std::abs(p.x - x) > spacing || std::abs(p.y - y) > spacing);
        if (apart) best = {x, y, map.error[i]};
      }
    if (best.x < 0) break;
    picks.push_back(best);
  }
  return picks;
}

// Tall maps (many row bands) whose errors take a few values, so that the largest ties across
// bands and the later picks fall in bands other than the first's.
TEST(WorstPixels, PicksAreTheGreedyRowMajorPicksAcrossManyBands) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    ErrorMap map;
    map.width = 37;
    map.height = 700;
    const std::size_t n = static_cast<std::size_t>(map.width) * map.height;
    map.error.resize(n);
    map.flags.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      map.error[i] = static_cast<float>(rng() % 6) / 8.0f;
      map.flags[i] = rng() % 5 == 0 ? ErrorMap::kCoveredA : kBoth;
    }
    const std::vector<MarkedPixel> got = worstPixels(map, 8, 12);
    const std::vector<MarkedPixel> want = greedyPicks(map, 8, 12);
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
      EXPECT_EQ(got[k].x, want[k].x) << trial << " " << k;
      EXPECT_EQ(got[k].y, want[k].y) << trial << " " << k;
      EXPECT_EQ(got[k].error, want[k].error);
    }
  }
}

TEST(WorstPixels, NothingToMarkWithoutAnErrorCoveredInBoth) {
  const core::Image a = test::filled(6, 6, 0.5f, 0.5f, 0.5f);
  EXPECT_TRUE(worstPixels(errorMap(a, a)).empty());
  core::Image b = a;
  b.pixel(1, 1)[3] = 0.0f;  // coverage only
  b.pixel(1, 1)[0] = 1.0f;
  EXPECT_TRUE(worstPixels(errorMap(a, b)).empty());
  EXPECT_TRUE(worstPixels(errorMap(a, a), 0).empty());
}

// The ring on the heatmap and on every panel of the strip is around the shading
// error, and no ring is around the larger coverage mismatch.
TEST(WorstPixels, HeatmapAndStripCircleTheMarkedPixel) {
  const auto [a, b] = coverageBeatsShading();
  const ErrorMap map = errorMap(a, b);
  const HeatmapLayout l = heatmapLayout(20, 20);
  const int r = markRadius(l.zoom);
  const auto ringAround = [&](const core::Image& pic, int ox, int oy, int x, int y) {
    const int cx = ox + x * l.zoom + l.zoom / 2, cy = oy + y * l.zoom + l.zoom / 2;
    int whites = 0;
    for (auto [dx, dy] : {std::pair{r, 0}, {-r, 0}, {0, r}, {0, -r}})
      whites += test::white(test::colourAt(pic, cx + dx, cy + dy));
    return whites == 4;
  };
  const core::Image heat = renderHeatmap(map);
  EXPECT_TRUE(ringAround(heat, 0, 0, 15, 12));
  EXPECT_TRUE(ringAround(heat, 0, 0, 2, 17));
  EXPECT_FALSE(ringAround(heat, 0, 0, 3, 4));
  const core::Image strip = renderTriptych(a, b, map);
  for (int ox : {10, 20 + l.mapWidth, 30 + 2 * l.mapWidth}) {
    EXPECT_TRUE(ringAround(strip, ox, 34, 15, 12)) << ox;
    EXPECT_FALSE(ringAround(strip, ox, 34, 3, 4)) << ox;
  }
}

}  // namespace
}  // namespace phongdiff::compare
