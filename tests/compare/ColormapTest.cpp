#include "phongdiff/compare/Colormap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "PictureTestSupport.hpp"
#include "phongdiff/compare/Heatmap.hpp"

namespace phongdiff::compare {
namespace {

// round(255 v) of a published float entry.
Rgb8 published(double r, double g, double b) {
  const auto byte = [](double v) { return static_cast<unsigned char>(std::lround(v * 255.0)); };
  return {byte(r), byte(g), byte(b)};
}

// Entries 0, 128 and 255 (t = 0, 0.5 -> round(127.5) = 128, 1) as matplotlib lists them
// (_magma_data, _viridis_data, _turbo_data), typed here from the published tables.
TEST(Colormap, EndsAndMiddleAreThePublishedEntries) {
  EXPECT_EQ(colormapColour(Colormap::Magma, 0.0), published(0.001462, 0.000466, 0.013866));
  EXPECT_EQ(colormapColour(Colormap::Magma, 0.5), published(0.716387, 0.214982, 0.475290));
  EXPECT_EQ(colormapColour(Colormap::Magma, 1.0), published(0.987053, 0.991438, 0.749504));
  EXPECT_EQ(colormapColour(Colormap::Viridis, 0.0), published(0.267004, 0.004874, 0.329415));
  EXPECT_EQ(colormapColour(Colormap::Viridis, 0.5), published(0.127568, 0.566949, 0.550556));
  EXPECT_EQ(colormapColour(Colormap::Viridis, 1.0), published(0.993248, 0.906157, 0.143936));
  EXPECT_EQ(colormapColour(Colormap::Turbo, 0.0), published(0.18995, 0.07176, 0.23217));
  EXPECT_EQ(colormapColour(Colormap::Turbo, 0.5), published(0.64362, 0.98999, 0.23356));
  EXPECT_EQ(colormapColour(Colormap::Turbo, 1.0), published(0.47960, 0.01583, 0.01055));
  // The same worked out by hand for magma's top: 0.987053 x 255 = 251.7 -> 252, ...
  EXPECT_EQ(colormapColour(Colormap::Magma, 1.0), (Rgb8{252, 253, 191}));
}

TEST(Colormap, OutOfRangeClampsAndNanIsTheTop) {
  for (Colormap m : {Colormap::Magma, Colormap::Viridis, Colormap::Turbo}) {
    EXPECT_EQ(colormapColour(m, -3.0), colormapTable(m)[0]);
    EXPECT_EQ(colormapColour(m, 7.0), colormapTable(m)[255]);
    EXPECT_EQ(colormapColour(m, std::numeric_limits<double>::quiet_NaN()), colormapTable(m)[255]);
  }
}

// OpenCV's COLORMAP_* tables come from the same publications by another route: every
// entry agrees to one 8-bit step (their float-to-byte conversion may differ).
TEST(Colormap, EveryEntryAgreesWithOpenCvToOneStep) {
  const std::pair<Colormap, int> maps[] = {{Colormap::Magma, cv::COLORMAP_MAGMA},
                                           {Colormap::Viridis, cv::COLORMAP_VIRIDIS},
                                           {Colormap::Turbo, cv::COLORMAP_TURBO}};
  for (const auto& [map, cvMap] : maps) {
    cv::Mat ramp(256, 1, CV_8UC1), colours;
    for (int i = 0; i < 256; ++i) ramp.at<unsigned char>(i) = static_cast<unsigned char>(i);
    cv::applyColorMap(ramp, colours, cvMap);
    for (int i = 0; i < 256; ++i) {
      const cv::Vec3b bgr = colours.at<cv::Vec3b>(i);
      const Rgb8 ours = colormapTable(map)[i];
      EXPECT_LE(std::abs(int(ours.r) - int(bgr[2])), 1) << colormapName(map) << " " << i;
      EXPECT_LE(std::abs(int(ours.g) - int(bgr[1])), 1) << colormapName(map) << " " << i;
      EXPECT_LE(std::abs(int(ours.b) - int(bgr[0])), 1) << colormapName(map) << " " << i;
    }
  }
}

double luma(const Rgb8& c) {
  return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
}

// Why magma stays the default (and viridis is offered): a larger error is always a
// lighter colour. Turbo's lightness rises and falls again, so it is not.
TEST(Colormap, MagmaAndViridisGetLighterWithTheErrorTurboDoesNot) {
  for (Colormap m : {Colormap::Magma, Colormap::Viridis})
    for (int i = 8; i < 256; ++i)
      EXPECT_GT(luma(colormapTable(m)[i]), luma(colormapTable(m)[i - 8])) << colormapName(m) << i;
  const auto& turbo = colormapTable(Colormap::Turbo);
  EXPECT_GT(luma(turbo[128]), luma(turbo[255]));
}

TEST(Colormap, NamesRoundTripAndUnknownNamesAreRefused) {
  for (Colormap m : {Colormap::Magma, Colormap::Viridis, Colormap::Turbo})
    EXPECT_EQ(colormapFromName(colormapName(m)), m);
  EXPECT_FALSE(colormapFromName("jet").has_value());
  EXPECT_FALSE(colormapFromName("Magma").has_value());
  EXPECT_EQ(HeatmapOptions{}.colormap, Colormap::Magma);
}

// The class colours must not be read as an error level in any of the three maps.
TEST(Colormap, ClassColoursAreOutsideEveryColormap) {
  const unsigned char(*marks[])[3] = {&kMismatchColour, &kVisibilityColour, &kNonFiniteColour};
  for (Colormap m : {Colormap::Magma, Colormap::Viridis, Colormap::Turbo})
    for (const auto* mark : marks)
      for (const Rgb8& c : colormapTable(m)) {
        const int d = std::abs(int(c.r) - (*mark)[0]) + std::abs(int(c.g) - (*mark)[1]) +
                      std::abs(int(c.b) - (*mark)[2]);
        EXPECT_GT(d, 60) << colormapName(m);
      }
}

TEST(Colormap, HeatmapDrawsWithTheChosenColormap) {
  ErrorMap map;
  map.width = 4;
  map.height = 1;
  map.error = {0.0f, 0.25f, 0.5f, 1.0f};
  map.flags.assign(4, ErrorMap::kCoveredA | ErrorMap::kCoveredB);
  HeatmapOptions o;
  o.log = false;
  o.marks = 0;
  for (Colormap m : {Colormap::Magma, Colormap::Viridis, Colormap::Turbo}) {
    o.colormap = m;
    const core::Image heat = renderHeatmap(map, o);
    const HeatmapLayout l = heatmapLayout(4, 1);
    for (int x = 0; x < 4; ++x) {
      EXPECT_EQ(test::mapColour(heat, l, x, 0), colormapColour(m, map.error[x]))
          << colormapName(m) << " " << x;
    }
  }
}

}  // namespace
}  // namespace phongdiff::compare
