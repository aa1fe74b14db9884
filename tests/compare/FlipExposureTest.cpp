// HDR-FLIP's exposure range and tone mapping (docs/flip.md, "HDR-FLIP").
#include <gtest/gtest.h>

#include <cmath>

#include "FlipExposureRange.hpp"
#include "TestImages.hpp"
#include "phongdiff/compare/Flip.hpp"

namespace phongdiff::compare {
namespace {

using test::filled;

// Grey pixels of luminance 1 (the median: index n / 2 of the sorted luminances), one of 10
// (the largest) and a few of 0.25.
core::Image knownLuminances() {
  core::Image image = filled(4, 4, 1, 1, 1);
  for (int x = 0; x < 4; ++x)
    image.pixel(x, 0)[0] = image.pixel(x, 0)[1] = image.pixel(x, 0)[2] = 0.25f;
  float* top = image.pixel(3, 3);
  top[0] = top[1] = top[2] = 10.0f;
  return image;
}

// ACES: the curve reaches 0.85 at x = 2.11887 (the larger root of (0.9036 - 0.85 x 0.8748) x^2
// + (0.018 - 0.85 x 0.354) x - 0.85 x 0.14), so start = log2(2.11887 / 10) = -2.23863, stop =
// log2(2.11887 / 1) = 1.08330, and ceil(3.32193) = 4 exposures.
TEST(FlipExposures, RangeOfAKnownImage) {
  const core::Image image = knownLuminances();
  const FlipExposures e = flipExposures({&image, PixelEncoding::Linear}, ToneMapper::Aces);
  EXPECT_NEAR(e.start, -2.23863, 1e-4);
  EXPECT_NEAR(e.stop, 1.08330, 1e-4);
  EXPECT_EQ(e.count, 4);
}

// Reinhard's curve x / (1 + x) is 0.85 at 5.66667; Hable's rational fit at 3.12775.
TEST(FlipExposures, RangeOfEachToneMapper) {
  const core::Image image = knownLuminances();
  const FlipExposures r = flipExposures({&image, PixelEncoding::Linear}, ToneMapper::Reinhard);
  EXPECT_NEAR(r.stop, std::log2(5.66667), 1e-4);
  EXPECT_NEAR(r.start, std::log2(5.66667 / 10), 1e-4);
  const FlipExposures h = flipExposures({&image, PixelEncoding::Linear}, ToneMapper::Hable);
  EXPECT_NEAR(h.stop, std::log2(3.12775), 1e-4);
  EXPECT_EQ(h.count, 4);
}

// A flat reference has no range: start = stop, and still the reference's two exposures.
TEST(FlipExposures, FlatReferenceHasTwoEqualExposures) {
  const core::Image image = filled(7, 5, 0.3f, 0.3f, 0.3f);
  const FlipExposures e = flipExposures({&image, PixelEncoding::Linear}, ToneMapper::Aces);
  EXPECT_EQ(e.start, e.stop);
  EXPECT_EQ(e.count, 2);
}

// More than half the pixels black: the median luminance is 0, the stop exposure infinite, and
// the reference evaluates no exposure; so does flip(): the map is 0, and it says why.
TEST(FlipExposures, MostlyBlackReferenceHasNoExposure) {
  core::Image reference = filled(10, 10, 0, 0, 0);
  for (int x = 0; x < 10; ++x)
    for (int y = 0; y < 4; ++y) reference.pixel(x, y)[0] = 2.0f;
  const FlipExposures e = flipExposures({&reference, PixelEncoding::Linear}, ToneMapper::Aces);
  EXPECT_EQ(e.count, 0);
  EXPECT_FALSE(std::isfinite(e.stop));
  const FlipResult r = flip({reference, PixelEncoding::Linear, ""},
                            {filled(10, 10, 1, 1, 1), PixelEncoding::Linear, ""});
  EXPECT_EQ(r.figures.mode, FlipMode::Hdr);
  EXPECT_EQ(r.figures.exposures->count, 0);
  EXPECT_EQ(r.figures.mean, 0.0);
  EXPECT_TRUE(r.figures.toJson()["exposures"]["stop"].is_null());
}

// Each exposure is LDR-FLIP of the exposed, tone-mapped, clamped pair; the map is the largest
// over them. One exposure's value is therefore never above the HDR map, and with a flat pair
// the map equals LDR-FLIP of the tone-mapped colours at the exposure that separates them most.
TEST(FlipExposures, HdrMapIsTheLargestExposure) {
  const core::Image a = filled(6, 6, 0.2f, 0.2f, 0.2f), b = filled(6, 6, 0.4f, 0.4f, 0.4f);
  FlipOptions hdr;
  hdr.mode = FlipMode::Hdr;
  const FlipResult r = flip({a, PixelEncoding::Linear, ""}, {b, PixelEncoding::Linear, ""}, hdr);
  ASSERT_EQ(r.figures.exposures->count, 2);  // a flat reference: start = stop
  // ACES at exposure e of x: (2.51 (0.6 x 2^e)^2 + 0.03 (0.6 x 2^e)) / (2.43 (..)^2 + 0.59 (..) +
  // 0.14); with x = 0.2 and 0.4 at stop = log2(2.11887 / 0.2) these are the tone-mapped greys.
  const double scale = 2.11887 / 0.2;
  const auto aces = [](double x) {
    const double v = 0.6 * x;
    return (2.51 * v * v + 0.03 * v) / (2.43 * v * v + 0.59 * v + 0.14);
  };
  const core::Image ta = filled(6, 6, aces(0.2 * scale), aces(0.2 * scale), aces(0.2 * scale));
  const core::Image tb = filled(6, 6, aces(0.4 * scale), aces(0.4 * scale), aces(0.4 * scale));
  FlipOptions ldr;
  ldr.mode = FlipMode::Ldr;
  const FlipResult expected =
      flip({ta, PixelEncoding::Linear, ""}, {tb, PixelEncoding::Linear, ""}, ldr);
  EXPECT_NEAR(r.figures.mean, expected.figures.mean, 1e-4);
}

// sRGB images can be compared with HDR-FLIP too: they are decoded to linear first.
TEST(FlipExposures, SrgbImagesDecodeBeforeExposure) {
  const core::Image a = filled(5, 5, 128 / 255.0f, 128 / 255.0f, 128 / 255.0f);
  const FlipExposures e = flipExposures({&a, PixelEncoding::Srgb8}, ToneMapper::Aces);
  // sRGB 128 is linear 0.215861.
  EXPECT_NEAR(e.stop, std::log2(2.11887 / 0.215861), 1e-4);
}

}  // namespace
}  // namespace phongdiff::compare
