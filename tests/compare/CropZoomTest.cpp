#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "PictureTestSupport.hpp"
#include "TestImages.hpp"
#include "phongdiff/compare/Heatmap.hpp"
#include "phongdiff/compare/PictureRegion.hpp"
#include "phongdiff/compare/SignedHeatmap.hpp"
#include "phongdiff/compare/Triptych.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"

namespace phongdiff::compare {
namespace {
using ::testing::HasSubstr;

// A 40x30 map, covered, error 0.001 (x + 1) (y + 1) / 1200 ... distinct per pixel.
ErrorMap gradient() {
  ErrorMap map;
  map.width = 40;
  map.height = 30;
  const std::size_t n = 40 * 30;
  map.error.resize(n);
  map.signedErrors.resize(n);
  map.flags.assign(n, ErrorMap::kCoveredA | ErrorMap::kCoveredB);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      const float e = 1e-4f * static_cast<float>((x + 1) * (y + 1));
      map.error[y * 40 + x] = e;
      map.signedErrors[y * 40 + x] = (x % 2) ? e : -e;
    }
  return map;
}

HeatmapOptions cropped(int x, int y, int w, int h, std::optional<int> zoom) {
  HeatmapOptions o;
  o.crop = Crop{x, y, w, h};
  o.zoom = zoom;
  return o;
}

TEST(CropZoom, RegionIsTheWholeImageAtItsAutoZoomByDefault) {
  const PictureRegion r = pictureRegion(40, 30, std::nullopt, std::nullopt);
  EXPECT_EQ(r.x, 0);
  EXPECT_EQ(r.width, 40);
  EXPECT_EQ(r.height, 30);
  EXPECT_EQ(r.zoom, 6);  // 256 / 40
  EXPECT_EQ(autoZoom(512, 300), 1);
  EXPECT_EQ(autoZoom(10, 4), 25);
  // A crop's default zoom is the autoZoom of the crop, which may exceed kMaxZoom.
  EXPECT_EQ(pictureRegion(40, 30, Crop{3, 4, 8, 5}, std::nullopt).zoom, 32);
  EXPECT_EQ(pictureRegion(40, 30, Crop{3, 4, 1, 2}, std::nullopt).zoom, 128);
  EXPECT_EQ(pictureRegion(1, 1, std::nullopt, std::nullopt).zoom, 256);
}

TEST(CropZoom, CropOutsideTheImageIsRefusedWithTheImageSize) {
  for (const Crop& c : {Crop{35, 0, 6, 5}, Crop{0, 26, 5, 5}, Crop{-1, 0, 5, 5}, Crop{0, 0, 0, 5},
                        Crop{0, 0, 40, 31}, Crop{2147483600, 0, 100, 1}}) {
    try {
      (void)pictureRegion(40, 30, c, 2);
      ADD_FAILURE() << c.x << "," << c.y << "," << c.width << "," << c.height;
    } catch (const core::InputError& e) {
      EXPECT_THAT(std::string(e.what()), HasSubstr("40x30 image")) << e.what();
    }
  }
  EXPECT_NO_THROW((void)pictureRegion(40, 30, Crop{0, 0, 40, 30}, 1));
  EXPECT_NO_THROW((void)pictureRegion(40, 30, Crop{39, 29, 1, 1}, 64));
}

TEST(CropZoom, ZoomIsOneToSixtyFourAndThePictureBounded) {
  EXPECT_THROW((void)pictureRegion(40, 30, std::nullopt, 0), core::InputError);
  EXPECT_THROW((void)pictureRegion(40, 30, std::nullopt, kMaxZoom + 1), core::InputError);
  EXPECT_NO_THROW((void)pictureRegion(40, 30, std::nullopt, kMaxZoom));
  // 300 x 64 = 19200 pixels a side: refused; the image itself at zoom 1 never is.
  EXPECT_THROW((void)pictureRegion(300, 10, std::nullopt, 64), core::InputError);
  EXPECT_NO_THROW((void)pictureRegion(20000, 10, std::nullopt, 1));
}

TEST(CropZoom, ZoomedPicturesMustFitTheMemoryLimit) {
  const std::uint64_t saved = core::MemoryBudget::limit();
  core::MemoryBudget::setLimit(std::uint64_t{64} << 20);
  // 200 x 64 = 12800 a side is allowed, but the strip would need about 7.6 GiB.
  EXPECT_THROW((void)pictureRegion(200, 150, std::nullopt, 64), core::InputError);
  EXPECT_NO_THROW((void)pictureRegion(200, 150, Crop{0, 0, 20, 20}, 8));
  core::MemoryBudget::setLimit(saved);
}

TEST(CropZoom, TinyImagesAndCropsAreDrawnAtTheirAutoZoom) {
  const core::Image one = test::filled(1, 1, 0.5f, 0.5f, 0.5f);
  core::Image other = one;
  other.pixel(0, 0)[0] = 0.25f;
  const ErrorMap map = errorMap(one, other);
  EXPECT_EQ(renderHeatmap(map).width, 256 + kHeatmapPanelWidth);
  EXPECT_EQ(renderSignedHeatmap(map).height, kHeatmapMinHeight);
  HeatmapOptions o;
  o.crop = Crop{0, 0, 1, 1};
  EXPECT_EQ(renderTriptych(one, other, map, {"A", "B", "C"}, o).width, 40 + 3 * 256 + 190);
}

TEST(CropZoom, CroppedHeatmapIsWTimesKByHTimesKPlusThePanel) {
  const core::Image heat = renderHeatmap(gradient(), cropped(10, 5, 12, 7, 9));
  EXPECT_EQ(heat.width, 12 * 9 + kHeatmapPanelWidth);
  EXPECT_EQ(heat.height, kHeatmapMinHeight);  // 7 x 9 = 63 < 360
  const core::Image tall = renderHeatmap(gradient(), cropped(0, 0, 10, 30, 20));
  EXPECT_EQ(tall.width, 10 * 20 + kHeatmapPanelWidth);
  EXPECT_EQ(tall.height, 30 * 20);
  const core::Image sign = renderSignedHeatmap(gradient(), cropped(10, 5, 12, 7, 9));
  EXPECT_EQ(sign.width, heat.width);
  EXPECT_EQ(sign.height, heat.height);
}

// A crop is a window onto the whole picture: each pixel keeps the colour it has there
// (the scale is the whole image's), drawn as a K x K block.
TEST(CropZoom, CropShowsTheSamePixelsEnlargedAsBlocks) {
  HeatmapOptions whole;
  whole.marks = 0;
  HeatmapOptions crop = cropped(10, 5, 12, 7, 9);
  crop.marks = 0;
  const ErrorMap map = gradient();
  const core::Image full = renderHeatmap(map, whole);
  const core::Image part = renderHeatmap(map, crop);
  const HeatmapLayout lf = heatmapLayout(40, 30, whole), lp = heatmapLayout(40, 30, crop);
  for (int y = 5; y < 12; ++y)
    for (int x = 10; x < 22; ++x) {
      const Rgb8 c = test::mapColour(full, lf, x, y);
      for (int dy = 0; dy < 9; ++dy)
        for (int dx = 0; dx < 9; ++dx)
          ASSERT_EQ(test::colourAt(part, (x - 10) * 9 + dx, (y - 5) * 9 + dy), c) << x << "," << y;
    }
  EXPECT_EQ(lp.mapWidth, 108);
  EXPECT_EQ(lp.mapHeight, 63);
}

// Strip: margins of 10 around and between, a 34-pixel caption band, the panels
// W*K x H*K and the heatmap beside them (docs/pictures.md).
TEST(CropZoom, CroppedStripHasPanelsOfTheCropSize) {
  const core::Image a = test::filled(40, 30, 0.5f, 0.5f, 0.5f);
  core::Image b = a;
  b.pixel(20, 10)[0] = 0.25f;
  const core::Image strip =
      renderTriptych(a, b, errorMap(a, b), {"A", "B", "|A - B|"}, cropped(16, 8, 10, 6, 12));
  const int panelW = 10 * 12;
  EXPECT_EQ(strip.width, 10 * 4 + panelW * 2 + panelW + kHeatmapPanelWidth);
  EXPECT_EQ(strip.height, 34 + kHeatmapMinHeight + 10);
  // Pixel (17, 8) of A at the top-left of the first panel, B's darker (20, 10) in the second.
  EXPECT_EQ(test::colourAt(strip, 10 + 12 + 1, 34 + 1), (Rgb8{128, 128, 128}));
  const int bx = 20 + panelW + (20 - 16) * 12, by = 34 + (10 - 8) * 12;
  EXPECT_EQ(test::colourAt(strip, bx + 6, by + 6), (Rgb8{64, 128, 128}));
  EXPECT_THROW(renderTriptych(a, b, errorMap(a, b), {"A", "B", "C"}, cropped(35, 0, 10, 5, 2)),
               core::InputError);
}

}  // namespace
}  // namespace phongdiff::compare
