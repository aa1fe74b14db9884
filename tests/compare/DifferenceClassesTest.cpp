#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/DifferenceClasses.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "TestImages.hpp"
#include "phongdiff/compare/Metrics.hpp"

namespace phongdiff::compare {
namespace {
using ::testing::HasSubstr;

std::int32_t& id(core::Image& image, int x, int y) {
  return image.primitive[static_cast<std::size_t>(y) * image.width + x];
}

// 5x2, a: grey 0.5 on triangle 7 except the background column x = 4 (white).
// b is a with one pixel of each class (errors exactly representable):
//   (0,0) coverage      b uncovered (white): error 0.5 in R, G, B
//   (1,0) visibility    b on triangle 8, R + 0.25
//   (2,0) shading       G + 0.125
//   (3,0) quantization  B + 2^-10 (< half a step, 1.96e-3)
//   (4,0) background    both uncovered, b's background 0.75: error 0.25 in R, G, B
//   (0,1) coverage wins over visibility: b uncovered, id 9, same colour
//   (1,1) visibility with equal colour: b on triangle 8
//   (2,1), (3,1), (4,1) equal (the last uncovered in both)
struct Pair {
  core::Image a, b;
};
Pair onePixelOfEachClass() {
  core::Image a = test::filled(5, 2, 0.5f, 0.5f, 0.5f, 1.0f);
  for (int y = 0; y < 2; ++y) {
    float* p = a.pixel(4, y);
    p[0] = p[1] = p[2] = 1.0f;
    p[3] = 0.0f;
  }
  a = test::withIds(a, 7);
  core::Image b = a;
  float* p = b.pixel(0, 0);
  p[0] = p[1] = p[2] = 1.0f;
  p[3] = 0.0f;
  id(b, 0, 0) = -1;
  b.pixel(1, 0)[0] = 0.75f;
  id(b, 1, 0) = 8;
  b.pixel(2, 0)[1] = 0.625f;
  b.pixel(3, 0)[2] = 0.5f + 0.0009765625f;
  p = b.pixel(4, 0);
  p[0] = p[1] = p[2] = 0.75f;
  b.pixel(0, 1)[3] = 0.0f;
  id(b, 0, 1) = 9;
  id(b, 1, 1) = 8;
  return {a, b};
}

TEST(DifferenceClasses, OnePixelOfEachClassIsCountedInItsClass) {
  const auto [a, b] = onePixelOfEachClass();
  EXPECT_EQ(classifyPixel(a, b, 0, 0, true), PixelClass::Coverage);
  EXPECT_EQ(classifyPixel(a, b, 1, 0, true), PixelClass::Visibility);
  EXPECT_EQ(classifyPixel(a, b, 2, 0, true), PixelClass::Shading);
  EXPECT_EQ(classifyPixel(a, b, 3, 0, true), PixelClass::Quantization);
  EXPECT_EQ(classifyPixel(a, b, 4, 0, true), PixelClass::Background);
  EXPECT_EQ(classifyPixel(a, b, 2, 1, true), PixelClass::Equal);
  const DifferenceClasses d = compare(a, b).metrics.classes;
  EXPECT_TRUE(d.ids);
  EXPECT_EQ(d.coverage.pixels, 2);
  EXPECT_EQ(d.visibility.pixels, 2);
  EXPECT_EQ(d.shading.pixels, 1);
  EXPECT_EQ(d.quantization.pixels, 1);
  EXPECT_EQ(d.background.pixels, 1);
  EXPECT_EQ(d.equal.pixels, 3);
  EXPECT_EQ(d.sameTriangle.pixels, 4);  // (2,0), (3,0), (2,1), (3,1)
}

TEST(DifferenceClasses, CoverageComesBeforeVisibilityAndVisibilityBeforeColour) {
  const auto [a, b] = onePixelOfEachClass();
  // (0,1): covered in a only and on another triangle, colours equal: coverage.
  EXPECT_EQ(classifyPixel(a, b, 0, 1, true), PixelClass::Coverage);
  // (1,1): other triangle with the same colour is still a visibility difference.
  EXPECT_EQ(classifyPixel(a, b, 1, 1, true), PixelClass::Visibility);
}

TEST(DifferenceClasses, PerClassFiguresAreOverThatClassOnly) {
  const auto [a, b] = onePixelOfEachClass();
  const DifferenceClasses d = compare(a, b).metrics.classes;
  // Coverage: (0,0) 0.5 x 3 and (0,1) 0: mse = 3 x 0.25 / 6.
  EXPECT_DOUBLE_EQ(d.coverage.mse, 0.125);
  EXPECT_NEAR(*d.coverage.psnrDb, 9.0308998699, 1e-9);  // 10 log10(8)
  EXPECT_DOUBLE_EQ(d.coverage.maxAbsError, 0.5);
  EXPECT_EQ(d.coverage.maxAbsErrorX, 0);
  EXPECT_EQ(d.coverage.maxAbsErrorY, 0);
  EXPECT_EQ(d.coverage.maxAbsErrorChannel, 0);
  EXPECT_DOUBLE_EQ(d.coverage.meanAbsError, 0.25);
  // Visibility: 0.25 in R of (1,0), nothing at (1,1).
  EXPECT_DOUBLE_EQ(d.visibility.mse, 0.0625 / 6.0);
  EXPECT_DOUBLE_EQ(d.visibility.maxAbsError, 0.25);
  EXPECT_EQ(d.visibility.maxAbsErrorX, 1);
  EXPECT_EQ(d.visibility.maxAbsErrorChannel, 0);
  EXPECT_DOUBLE_EQ(d.visibility.meanAbsError, 0.25 / 6.0);
  // Shading: 0.125 in G of one pixel.
  EXPECT_DOUBLE_EQ(d.shading.mse, 0.015625 / 3.0);
  EXPECT_NEAR(*d.shading.psnrDb, 22.8330122870, 1e-9);  // 10 log10(192)
  EXPECT_EQ(d.shading.maxAbsErrorX, 2);
  EXPECT_EQ(d.shading.maxAbsErrorY, 0);
  EXPECT_EQ(d.shading.maxAbsErrorChannel, 1);
  // Quantization: 2^-10 in B.
  EXPECT_DOUBLE_EQ(d.quantization.mse, std::ldexp(1.0, -20) / 3.0);
  EXPECT_DOUBLE_EQ(d.quantization.maxAbsError, 0.0009765625);
  EXPECT_EQ(d.quantization.maxAbsErrorX, 3);
  EXPECT_EQ(d.quantization.maxAbsErrorChannel, 2);
  // Background: 0.25 in each channel of (4,0).
  EXPECT_DOUBLE_EQ(d.background.mse, 0.0625);
  EXPECT_EQ(d.background.maxAbsErrorX, 4);
  // Equal: nothing.
  EXPECT_EQ(d.equal.mse, 0.0);
  EXPECT_FALSE(d.equal.psnrDb.has_value());
  EXPECT_EQ(d.equal.maxAbsErrorChannel, -1);
  // Same triangle: the shading and the quantization pixel over 4 pixels.
  EXPECT_DOUBLE_EQ(d.sameTriangle.mse, (0.015625 + std::ldexp(1.0, -20)) / 12.0);
  EXPECT_NEAR(*d.sameTriangle.psnrDb, 28.8533471361, 1e-9);
  EXPECT_DOUBLE_EQ(d.sameTriangle.maxAbsError, 0.125);
  EXPECT_EQ(d.sameTriangle.maxAbsErrorX, 2);
}

TEST(DifferenceClasses, WithoutIdsVisibilityFallsIntoColourClasses) {
  auto [a, b] = onePixelOfEachClass();
  b.primitive.clear();  // as read from a file
  EXPECT_FALSE(hasTriangleIds(a, b));
  const DifferenceClasses d = compare(a, b).metrics.classes;
  EXPECT_FALSE(d.ids);
  EXPECT_EQ(d.coverage.pixels, 2);
  EXPECT_EQ(d.visibility.pixels, 0);
  EXPECT_EQ(d.shading.pixels, 2);  // (1,0) R + 0.25 and (2,0)
  EXPECT_EQ(d.quantization.pixels, 1);
  EXPECT_EQ(d.background.pixels, 1);
  EXPECT_EQ(d.equal.pixels, 4);  // (1,1) now too
  EXPECT_EQ(d.sameTriangle.pixels, 0);
  const nlohmann::json j = d.toJson();
  EXPECT_FALSE(j["ids"].get<bool>());
  EXPECT_TRUE(j["visibility"].is_null());
  EXPECT_TRUE(j["same_triangle"].is_null());
  EXPECT_THAT(j["note"].get<std::string>(), HasSubstr("visibility"));
  EXPECT_EQ(j["shading"]["pixels"], 2);
}

TEST(DifferenceClasses, HalfAnEightBitStepSeparatesShadingFromQuantization) {
  core::Image a = test::withIds(test::filled(2, 1, 0.0f, 0.0f, 0.0f), 0);
  core::Image b = a;
  b.pixel(0, 0)[0] = 0.0020f;  // above 0.5 / 255 = 0.00196
  b.pixel(1, 0)[0] = 0.0019f;  // below
  EXPECT_EQ(classifyPixel(a, b, 0, 0, true), PixelClass::Shading);
  EXPECT_EQ(classifyPixel(a, b, 1, 0, true), PixelClass::Quantization);
}

TEST(DifferenceClasses, SameTrianglePsnrIgnoresCoverageAndVisibility) {
  // 100x100 on one triangle, every pixel's R off by 2^-20 (float rounding size).
  core::Image a = test::withIds(test::filled(100, 100, 0.5f, 0.5f, 0.5f), 3);
  core::Image b = a;
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x) b.pixel(x, y)[0] = 0.5f + std::ldexp(1.0f, -20);
  id(b, 10, 10) = 4;  // one visibility pixel with a large error
  b.pixel(10, 10)[1] = 1.0f;
  b.pixel(20, 20)[3] = 0.0f;  // one coverage pixel
  const Metrics m = compare(a, b).metrics;
  const Figures& same = m.classes.sameTriangle;
  EXPECT_EQ(same.pixels, 9998);
  // mse = 2^-40 / 3: PSNR = 10 log10(3 x 2^40) = 125.18 dB.
  EXPECT_DOUBLE_EQ(same.mse, std::ldexp(1.0, -40) / 3.0);
  EXPECT_NEAR(*same.psnrDb, 125.1832108128, 1e-8);
  EXPECT_DOUBLE_EQ(same.maxAbsError, std::ldexp(1.0, -20));
  EXPECT_EQ(m.classes.quantization.pixels, 9998);
  EXPECT_EQ(m.classes.visibility.pixels, 1);
  EXPECT_EQ(m.classes.coverage.pixels, 1);
  // All pixels: mse = (0.25 + 10^4 x 2^-40) / 30000, dominated by the visibility pixel.
  EXPECT_NEAR(*m.all.psnrDb, 50.7918, 1e-4);
}

TEST(DifferenceClasses, MetricsJsonCarriesTheClasses) {
  const auto [a, b] = onePixelOfEachClass();
  const nlohmann::json j = compare(a, b).metrics.toJson();
  ASSERT_TRUE(j.contains("classes"));
  const nlohmann::json& c = j["classes"];
  EXPECT_TRUE(c["ids"].get<bool>());
  for (const char* k : {"coverage", "visibility", "shading", "quantization", "background", "equal",
                        "same_triangle"})
    for (const char* f : {"pixels", "mse", "rmse", "psnr_db", "max_abs_error", "max_abs_error_at",
                          "mean_abs_error"})
      EXPECT_TRUE(c[k].contains(f)) << k << "." << f;
  EXPECT_EQ(c["visibility"]["pixels"], 2);
  EXPECT_EQ(c["shading"]["max_abs_error_at"]["channel"], 1);
  EXPECT_TRUE(c["equal"]["psnr_db"].is_null());
  EXPECT_FALSE(c.contains("note"));
  // The class counts add up to all pixels.
  long total = 0;
  for (const char* k : {"coverage", "visibility", "shading", "quantization", "background", "equal"})
    total += c[k]["pixels"].get<long>();
  EXPECT_EQ(total, 10);
}

TEST(DifferenceClasses, IdBufferOfTheWrongSizeIsRejected) {
  core::Image a = test::withIds(test::filled(3, 3, 0, 0, 0), 0);
  core::Image b = a;
  b.primitive.pop_back();
  EXPECT_THROW(compare(a, b), std::invalid_argument);
}

}  // namespace
}  // namespace phongdiff::compare
