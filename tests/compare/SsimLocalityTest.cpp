// SSIM at a pixel depends on its 11x11 window alone, bit for bit, however the image around it
// is cut into bands and column strips: the value at the centre of an 11x11 crop (whose window
// needs no reflection) is the value at the same pixel of the whole, wide image.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>

#include "phongdiff/compare/StructuralSimilarity.hpp"

namespace phongdiff::compare {
namespace {

core::Image randomImage(int w, int h, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> value(0.0f, 1.0f);
  core::Image image(w, h);
  for (float& v : image.rgba) v = value(random);
  return image;
}

core::Image crop(const core::Image& image, int x0, int y0, int side) {
  core::Image out(side, side);
  for (int y = 0; y < side; ++y)
    std::memcpy(out.pixel(0, y), image.pixel(x0, y0 + y), sizeof(float) * 4 * side);
  return out;
}

TEST(SsimLocality, EveryPixelIsItsOwnWindowsValueAcrossStripsAndBands) {
  const int w = 1100, h = 40;  // three column strips of the filter, the last narrow
  const core::Image a = randomImage(w, h, 1);
  const core::Image b = randomImage(w, h, 2);
  for (const int threads : {1, 2, 3}) {
    const SsimResult whole = structuralSimilarityDetailed(a, b, {.threads = threads, .map = true});
    for (const int x : {5, 506, 510, 511, 512, 513, 517, 1023, 1024, 1094})
      for (const int y : {5, 19, 20, 34}) {
        const SsimResult local = structuralSimilarityDetailed(
            crop(a, x - 5, y - 5, 11), crop(b, x - 5, y - 5, 11), {.threads = 1, .map = true});
        const float expected = local.map[5 * 11 + 5];
        const float got = whole.map[static_cast<std::size_t>(y) * w + x];
        EXPECT_EQ(std::memcmp(&got, &expected, sizeof got), 0)
            << "(" << x << ", " << y << ") threads " << threads << ": " << got << " vs "
            << expected;
      }
  }
}

}  // namespace
}  // namespace phongdiff::compare
