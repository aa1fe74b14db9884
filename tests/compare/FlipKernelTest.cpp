// The AVX2 ꟻLIP kernel against the scalar one (FlipKernels.hpp): the same filters bit for
// bit, pow within a stated bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "FlipFilters.hpp"
#include "FlipKernels.hpp"
#include "FlipPass.hpp"
#include "TestImages.hpp"

namespace phongdiff::compare {
namespace {

core::Image noise(int w, int h, unsigned seed, float scale) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> v(0.0f, scale);
  core::Image image(w, h);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = i % 4 == 3 ? 1.0f : v(rng);
  return image;
}

// Converts one padded row with each kernel: identical values (no pow in the conversion).
TEST(FlipKernel, ConversionIsTheScalarsBits) {
  if (!flipAvx2Supported()) GTEST_SKIP() << "no AVX2 + FMA on this CPU";
  std::vector<float> r(64), g(64), b(64);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> v(-0.5f, 30.0f);
  for (int i = 0; i < 64; ++i) r[i] = v(rng), g[i] = v(rng), b[i] = v(rng);
  const float curve[6] = {0.9036f, 0.018f, 0.0f, 0.8748f, 0.354f, 0.14f};
  for (FlipTone tone : {FlipTone::Clamp, FlipTone::Curve, FlipTone::Reinhard}) {
    std::vector<float> out[2][4];
    const FlipKernels* kernels[2] = {&scalarFlipKernels(), &avx2FlipKernels()};
    for (int k = 0; k < 2; ++k) {
      for (auto& o : out[k]) o.resize(64);
      kernels[k]->convert({r.data(), g.data(), b.data(), 64, tone, 1.7f, curve, out[k][0].data(),
                           out[k][1].data(), out[k][2].data(), out[k][3].data()});
    }
    for (int p = 0; p < 4; ++p) EXPECT_EQ(out[0][p], out[1][p]) << static_cast<int>(tone) << p;
  }
}

// Whole maps: the kernels differ only in pow (AVX2: exp2 and log2 polynomials, about 2e-7
// relative), which the errors carry with little gain: within 1e-5 everywhere.
TEST(FlipKernel, MapsAgreeWithinTheBound) {
  if (!flipAvx2Supported()) GTEST_SKIP() << "no AVX2 + FMA on this CPU";
  const core::Image a = noise(77, 45, 2, 1.0f), b = noise(77, 45, 3, 1.0f);
  const FlipFilters filters = flipFilters(67.02f);
  const FlipSource sa{&a, PixelEncoding::Linear}, sb{&b, PixelEncoding::Linear};
  std::vector<float> maps[2];
  for (int k = 0; k < 2; ++k) {
    maps[k].assign(77 * 45, 0.0f);
    FlipPass(sa, sb, filters, 2, k == 0 ? scalarFlipKernels() : avx2FlipKernels())
        .run({}, maps[k], false);
  }
  double worst = 0.0;
  for (std::size_t i = 0; i < maps[0].size(); ++i)
    worst = std::max(worst, std::abs(double(maps[0][i]) - maps[1][i]));
  EXPECT_LT(worst, 1e-5);
  EXPECT_GT(*std::max_element(maps[0].begin(), maps[0].end()), 0.1f);  // not a trivial pair
}

}  // namespace
}  // namespace phongdiff::compare
