// ꟻLIP (compare::flip): hand-worked values, agreement with the plain double model of
// FlipModel.hpp, and the metric's invariants (docs/flip.md).
#include "phongdiff/compare/Flip.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "FlipModel.hpp"
#include "TestImages.hpp"

namespace phongdiff::compare {
namespace {

using test::filled;

FlipResult ldr(const core::Image& reference, const core::Image& testImage,
               FlipOptions options = {}) {
  options.mode = FlipMode::Ldr;
  return flip({reference, PixelEncoding::Linear, "reference"},
              {testImage, PixelEncoding::Linear, "test"}, options);
}

// Noise of every colour, the kind of image where every filter and clamp is exercised.
core::Image noise(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> v(0.0f, 1.0f);
  core::Image image(w, h);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = i % 4 == 3 ? 1.0f : v(rng);
  return image;
}

// Two flat images: every filter reproduces the colour (its weights sum to 1), the edge and
// point detectors see nothing (their weights sum to 0), so the error is the colour term alone.
// Linear black against white: L* 0 and 100, a* = b* = 0, HyAB 100, 100^0.7 = 25.1189; green
// to blue is HyAB 203.3017, cmax = 41.2761, pccmax = 0.4 cmax = 16.5104; 25.1189 is above it:
// 0.95 + (25.1189 - 16.5104) / (41.2761 - 16.5104) x 0.05 = 0.96738.
TEST(Flip, FlatBlackAgainstWhiteIsTheColourTermAlone) {
  const FlipResult r = ldr(filled(24, 16, 0, 0, 0), filled(24, 16, 1, 1, 1));
  for (float v : r.map.values) EXPECT_NEAR(v, 0.96738, 2e-5);
  EXPECT_NEAR(r.figures.mean, 0.96738, 2e-5);
  EXPECT_NEAR(r.figures.min, r.figures.max, 1e-6);
}

// Linear grey 0.5 against 0.25: L* 76.0693 and 57.0754, HyAB 18.9938, ^0.7 = 7.85288, below
// pccmax: 7.85288 x 0.95 / 16.5104 = 0.45185. Within 1e-4: the edge and point filters'
// weights cancel to float rounding (1e-8), whose square root, the feature term, is 1e-4 of the
// exponent (the reference computes the same).
TEST(Flip, FlatGreysBelowTheKneeScaleLinearly) {
  const FlipResult r = ldr(filled(9, 31, 0.5f, 0.5f, 0.5f), filled(9, 31, 0.25f, 0.25f, 0.25f));
  for (float v : r.map.values) EXPECT_NEAR(v, 0.45185, 1e-4);
}

// An 8-bit sRGB pair as a PNG gives it: (200, 30, 90) and (190, 60, 80) decode to linear
// (0.57758, 0.012983, 0.10224) and (0.51492, 0.045186, 0.080220); Hunt-adjusted CIELAB
// (44.158, 29.060, 4.685) and (45.303, 24.055, 8.186); HyAB 7.2529, ^0.7 = 4.00276, x 0.95 /
// 16.5104 = 0.23032.
TEST(Flip, FlatSrgbPairDecodesLikeThePng) {
  const core::Image a = filled(20, 20, 200 / 255.0f, 30 / 255.0f, 90 / 255.0f);
  const core::Image b = filled(20, 20, 190 / 255.0f, 60 / 255.0f, 80 / 255.0f);
  const FlipResult r = flip({a, PixelEncoding::Srgb8, "a"}, {b, PixelEncoding::Srgb8, "b"});
  EXPECT_EQ(r.figures.mode, FlipMode::Ldr);
  for (float v : r.map.values) EXPECT_NEAR(v, 0.23032, 1e-4);
}

// One white pixel on black: the error is largest at the point, mirror-symmetric about it, and
// exactly 0 where neither filter reaches it (beyond the larger radius, 10 px at 67 ppd).
TEST(Flip, SinglePixelPointIsSymmetricAndLocal) {
  constexpr int kSize = 41, kCentre = 20;
  core::Image point = filled(kSize, kSize, 0, 0, 0);
  float* p = point.pixel(kCentre, kCentre);
  p[0] = p[1] = p[2] = 1.0f;
  const FlipResult r = ldr(filled(kSize, kSize, 0, 0, 0), point);
  const auto at = [&](int x, int y) {
    return r.map.values[static_cast<std::size_t>(y) * kSize + x];
  };
  const float top = at(kCentre, kCentre);
  EXPECT_EQ(r.figures.max, top);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const int d = std::max(std::abs(x - kCentre), std::abs(y - kCentre));
      if (d > 10) {
        EXPECT_EQ(at(x, y), 0.0f) << x << ", " << y;
      }
      // Mirror images sum their taps in another order: float rounding, which the feature
      // term's square root raises to a few 1e-5 where the colour term is small.
      EXPECT_NEAR(at(x, y), at(2 * kCentre - x, y), 3e-5) << x << ", " << y;
      EXPECT_NEAR(at(x, y), at(x, 2 * kCentre - y), 3e-5) << x << ", " << y;
      EXPECT_NEAR(at(x, y), at(y, x), 3e-5) << x << ", " << y;
    }
  // The plain double model of the papers gives the same map.
  const auto model = test::flipModel(filled(kSize, kSize, 0, 0, 0), point, 67.0206);
  EXPECT_GT(test::expectAgreesWithModel(r.map.values, model, 1e-4), 20u);
  EXPECT_NEAR(top, model[kCentre * kSize + kCentre].error, 1e-4);
}

// A vertical black-white edge against the same edge a pixel further right: every row has the
// same errors, the columns far from the edges (beyond the filters' 10 px) have none, and the
// values are the model's.
TEST(Flip, EdgeShiftedByOnePixel) {
  constexpr int kW = 48, kH = 12;
  const auto edge = [&](int at) {
    core::Image im = filled(kW, kH, 0, 0, 0);
    for (int y = 0; y < kH; ++y)
      for (int x = at; x < kW; ++x) im.pixel(x, y)[0] = im.pixel(x, y)[1] = im.pixel(x, y)[2] = 1;
    return im;
  };
  const core::Image a = edge(24), b = edge(25);
  const FlipResult r = ldr(a, b);
  for (int y = 1; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      EXPECT_EQ(r.map.values[static_cast<std::size_t>(y) * kW + x],
                r.map.values[static_cast<std::size_t>(x)]);
  for (int x = 0; x < kW; ++x)
    if (x < 24 - 10 || x > 24 + 10) {
      EXPECT_EQ(r.map.values[static_cast<std::size_t>(x)], 0.0f) << x;
    }
  EXPECT_GT(r.figures.max, 0.5);
  EXPECT_GT(test::expectAgreesWithModel(r.map.values, test::flipModel(a, b, 67.0206), 1e-4),
            4u * kH);
}

// Random colours on an odd size smaller than the filters in one direction: borders clamp
// as the model's indices do.
TEST(Flip, NoiseOnAnOddSizeAgreesWithTheModel) {
  const core::Image a = noise(23, 7, 1), b = noise(23, 7, 2);
  const FlipResult r = ldr(a, b);
  EXPECT_GT(test::expectAgreesWithModel(r.map.values, test::flipModel(a, b, 67.0206), 1e-4), 150u);
  // And at another viewing distance.
  FlipOptions o;
  o.ppd = 20.0f;
  const FlipResult near = ldr(a, b, o);
  EXPECT_GT(test::expectAgreesWithModel(near.map.values, test::flipModel(a, b, 20.0), 1e-4), 150u);
}

TEST(Flip, OnePixelImages) {
  const FlipResult r = ldr(filled(1, 1, 0, 0, 0), filled(1, 1, 1, 1, 1));
  ASSERT_EQ(r.map.values.size(), 1u);
  EXPECT_NEAR(r.map.values[0], 0.96738, 2e-5);
}

TEST(Flip, IdenticalImagesAreZeroEverywhere) {
  const core::Image a = noise(64, 40, 3);
  for (FlipMode mode : {FlipMode::Ldr, FlipMode::Hdr}) {
    FlipOptions o;
    o.mode = mode;
    const FlipResult r = flip({a, PixelEncoding::Linear, ""}, {a, PixelEncoding::Linear, ""}, o);
    for (float v : r.map.values) ASSERT_EQ(v, 0.0f);
    EXPECT_EQ(r.figures.mean, 0.0);
    EXPECT_EQ(r.figures.weightedMedian, 0.0);
    EXPECT_EQ(r.figures.histogram[0], 64 * 40);
  }
}

// LDR-FLIP treats its two images alike (HyAB and the feature difference are symmetric), to
// the bit; HDR-FLIP does not: its exposures come from the reference alone.
TEST(Flip, LdrIsSymmetricHdrIsNot) {
  const core::Image a = noise(30, 30, 4), b = noise(30, 30, 5);
  EXPECT_EQ(ldr(a, b).map.values, ldr(b, a).map.values);
  core::Image bright = a;
  for (std::size_t i = 0; i < bright.rgba.size(); ++i)
    if (i % 4 != 3) bright.rgba[i] *= 8.0f;
  FlipOptions o;
  o.mode = FlipMode::Hdr;
  const FlipResult ab =
      flip({a, PixelEncoding::Linear, ""}, {bright, PixelEncoding::Linear, ""}, o);
  const FlipResult ba =
      flip({bright, PixelEncoding::Linear, ""}, {a, PixelEncoding::Linear, ""}, o);
  EXPECT_NE(ab.figures.exposures->start, ba.figures.exposures->start);
  EXPECT_NE(ab.figures.mean, ba.figures.mean);
}

TEST(Flip, ValuesStayInTheUnitInterval) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<float> hdr(0.0f, 50.0f);
  core::Image a = noise(50, 50, 7), b = noise(50, 50, 8);
  for (std::size_t i = 0; i < a.rgba.size(); i += 7) a.rgba[i] = hdr(rng);  // some HDR values
  for (FlipMode mode : {FlipMode::Ldr, FlipMode::Hdr}) {
    FlipOptions o;
    o.mode = mode;
    const FlipResult r = flip({a, PixelEncoding::Linear, ""}, {b, PixelEncoding::Linear, ""}, o);
    for (float v : r.map.values) ASSERT_TRUE(v >= 0.0f && v <= 1.0f) << v;
  }
}

TEST(Flip, ThreadCountChangesNoBit) {
  const core::Image a = noise(97, 211, 9), b = noise(97, 211, 10);
  FlipOptions one, many;
  one.threads = 1;
  many.threads = 5;
  EXPECT_EQ(ldr(a, b, one).map.values, ldr(a, b, many).map.values);
}

TEST(Flip, ModeFollowsTheEncodings) {
  const FlipOptions automatic;
  EXPECT_EQ(flipModeFor(PixelEncoding::Srgb8, PixelEncoding::Srgb16, automatic), FlipMode::Ldr);
  EXPECT_EQ(flipModeFor(PixelEncoding::Srgb8, PixelEncoding::Linear, automatic), FlipMode::Hdr);
  EXPECT_EQ(flipModeFor(PixelEncoding::Linear, PixelEncoding::Linear, automatic), FlipMode::Hdr);
  FlipOptions forced;
  forced.mode = FlipMode::Ldr;
  EXPECT_EQ(flipModeFor(PixelEncoding::Linear, PixelEncoding::Linear, forced), FlipMode::Ldr);
}

// The reference's observer: 0.7 m from a 0.7 m wide display of 3840 pixels.
TEST(Flip, DefaultPixelsPerDegree) {
  EXPECT_NEAR(defaultPixelsPerDegree(), 0.7 * 3840 / 0.7 * 3.14159265358979 / 180, 1e-4);
  EXPECT_NEAR(pixelsPerDegree(1.0f, 0.5f, 1920.0f), 3840 * 3.14159265358979 / 180, 1e-3);
}

}  // namespace
}  // namespace phongdiff::compare
