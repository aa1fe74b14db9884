// ꟻLIP's bad input: library errors with one line, never a NaN figure (docs/flip.md).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <opencv2/imgcodecs.hpp>

#include "TestImages.hpp"
#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/Flip.hpp"
#include "phongdiff/compare/PixelEncoding.hpp"
#include "phongdiff/core/InputError.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::compare {
namespace {

using test::filled;
using ::testing::HasSubstr;

std::string flipError(const core::Image& a, const core::Image& b, FlipOptions o = {}) {
  try {
    (void)flip({a, PixelEncoding::Linear, "a.exr"}, {b, PixelEncoding::Linear, "b.exr"}, o);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(FlipInput, PixelsPerDegreeOutsideTheRangeIsRefused) {
  const core::Image a = filled(8, 8, 0.5f, 0.5f, 0.5f);
  for (float ppd : {0.0f, -3.0f, 1.0f, 1001.0f, std::numeric_limits<float>::quiet_NaN(),
                    std::numeric_limits<float>::infinity()}) {
    FlipOptions o;
    o.ppd = ppd;
    EXPECT_THAT(flipError(a, a, o), HasSubstr("pixels per degree: expected a finite number in "
                                              "[1.75, 1000]"))
        << ppd;
  }
  FlipOptions edge;
  edge.ppd = kMinPixelsPerDegree;  // the smallest accepted gives finite values
  const FlipResult r = flip({a, PixelEncoding::Linear, ""},
                            {filled(8, 8, 0, 0, 0), PixelEncoding::Linear, ""}, edge);
  EXPECT_TRUE(std::isfinite(r.figures.mean));
}

TEST(FlipInput, DifferentSizesAreRefused) {
  EXPECT_EQ(flipError(filled(8, 8, 0, 0, 0), filled(8, 9, 0, 0, 0)),
            "image sizes differ: 8x8 vs 8x9");
}

TEST(FlipInput, EmptyImagesAreRefused) {
  EXPECT_THAT(flipError(core::Image(0, 0), core::Image(0, 0)), HasSubstr("empty"));
}

// A NaN or an infinity is named as non-finite, with where the first one is; never a NaN mean.
TEST(FlipInput, NonFiniteValuesAreNamedNotAveraged) {
  core::Image b = filled(8, 8, 0.5f, 0.5f, 0.5f);
  b.pixel(3, 2)[1] = std::numeric_limits<float>::quiet_NaN();
  b.pixel(5, 6)[0] = std::numeric_limits<float>::infinity();
  for (FlipMode mode : {FlipMode::Ldr, FlipMode::Hdr}) {
    FlipOptions o;
    o.mode = mode;
    EXPECT_EQ(flipError(filled(8, 8, 0.5f, 0.5f, 0.5f), b, o),
              "b.exr: 2 non-finite pixels (the first at x 3, y 2); ꟻLIP needs finite values");
  }
  // Alpha is not ꟻLIP's business.
  core::Image a = filled(8, 8, 0.5f, 0.5f, 0.5f);
  a.pixel(0, 0)[3] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(flipError(a, a), "no error");
}

TEST(FlipInput, CompareRefusesABadPpdBeforeTheWork) {
  const core::Image a = filled(8, 8, 0.5f, 0.5f, 0.5f);
  CompareOptions o;
  o.flip = FlipRequest{};
  o.flip->options.ppd = 0.0f;
  EXPECT_THROW((void)compare(a, a, o), core::InputError);
}

TEST(PixelEncoding, TakenFromTheFileNotItsName) {
  phongdiff::test::TempDir dir;
  ASSERT_TRUE(cv::imwrite(dir.file("eight.exr.png"), cv::Mat(2, 3, CV_8UC3, cv::Scalar(1, 2, 3))));
  ASSERT_TRUE(cv::imwrite(dir.file("sixteen.png"), cv::Mat(2, 3, CV_16UC3, cv::Scalar(1, 2, 3))));
  ASSERT_TRUE(cv::imwrite(dir.file("grey.png"), cv::Mat(2, 3, CV_8UC1, cv::Scalar(7))));
  EXPECT_EQ(pixelEncodingOf(dir.file("eight.exr.png")), PixelEncoding::Srgb8);
  EXPECT_EQ(pixelEncodingOf(dir.file("sixteen.png")), PixelEncoding::Srgb16);
  EXPECT_EQ(pixelEncodingOf(dir.file("grey.png")), PixelEncoding::Srgb8);
  EXPECT_THAT(
      [&] {
        try {
          (void)pixelEncodingOf(dir.write("notes.png", "hello"));
        } catch (const core::InputError& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      HasSubstr("notes.png: not a PNG or EXR image"));
  EXPECT_THROW((void)pixelEncodingOf(dir.file("absent.png")), core::InputError);
}

}  // namespace
}  // namespace phongdiff::compare
