// Binning's band spans in eight lanes against the scalar formula (pixelRows of the snapped
// y extremes, divided into bands), triangle by triangle: random meshes with rows on and
// next to pixel-centre boundaries, above, below and across the framebuffer, vertices with
// outcodes (kOutsideFixedY: they go to the caller's scalar path, in order), every tail length, and
// the least and greatest band. Counts show that each case was reached.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "BandSpansAvx2.hpp"
#include "FillConvention.hpp"
#include "TriangleSetup.hpp"
#include "phongdiff/software/SimdKernel.hpp"

namespace phongdiff::software {
namespace {

constexpr int kBandShift = 5;

struct Counts {
  std::size_t drawn = 0, noRows = 0, clipped = 0, multiBand = 0;
};

// One random mesh through the lanes; every span and the scalar list compared.
void check(std::mt19937& rng, std::size_t vertices, std::size_t n, int height, Counts& counts) {
  std::uniform_int_distribution<int> row(-3, height + 3);
  std::uniform_int_distribution<int> jitter(-2, 2), pick(0, 9), near(0, 1);
  std::vector<std::int32_t> fixedY(vertices);
  std::vector<std::uint32_t> code(vertices);
  for (std::size_t v = 0; v < vertices; ++v) {
    // On a pixel row boundary (a multiple of 256), next to one, or anywhere.
    const int kind = pick(rng);
    // Mostly rows that follow the vertex order, as a mesh's do, from above the framebuffer
    // to below it; sometimes any row.
    const int ordered =
        static_cast<int>(static_cast<long>(v) * (height + 6) / static_cast<long>(vertices)) - 3 +
        near(rng);
    const std::int32_t base = (pick(rng) < 8 ? ordered : row(rng)) * kFixedOne;
    fixedY[v] = kind < 3 ? base : kind < 6 ? base + jitter(rng) : base + (rng() & 255);
    code[v] = pick(rng) == 0 ? (pick(rng) < 5 ? 1u << (rng() % 6) : 1u << 31) : 0u;
  }
  std::uniform_int_distribution<std::uint32_t> vertex(0, static_cast<std::uint32_t>(vertices - 1));
  std::vector<glm::uvec3> tris(n);
  for (glm::uvec3& t : tris) {
    t.x = vertex(rng);
    // Mostly near neighbours, as in a mesh, so that spans stay within a few bands.
    t.y = pick(rng) < 7 ? std::min<std::uint32_t>(t.x + 1, static_cast<std::uint32_t>(vertices - 1))
                        : vertex(rng);
    t.z = pick(rng) < 7 ? std::min<std::uint32_t>(t.x + 2, static_cast<std::uint32_t>(vertices - 1))
                        : vertex(rng);
  }
  constexpr std::uint32_t kUnwritten = 0xDEADBEEF;
  std::vector<std::uint32_t> span(n + 8, kUnwritten), scalar(n + 8, kUnwritten);
  // As the vertex stage leaves them: a vertex with a code has kOutsideFixedY.
  std::vector<std::int32_t> binningY = fixedY;
  for (std::size_t v = 0; v < vertices; ++v)
    if (code[v] != 0) binningY[v] = kOutsideFixedY;
  const BandSpanInput in{tris.data(), n, binningY.data(), height, kBandShift};
  const std::size_t nScalar = bandSpansAvx2(in, span.data(), scalar.data());
  std::vector<std::uint32_t> expectedScalar;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::uvec3 t = tris[i];
    if ((code[t.x] | code[t.y] | code[t.z]) != 0) {
      expectedScalar.push_back(static_cast<std::uint32_t>(i));
      ++counts.clipped;
      continue;
    }
    const std::int32_t y0 = fixedY[t.x], y1 = fixedY[t.y], y2 = fixedY[t.z];
    const PixelRows rows = pixelRows(std::min({y0, y1, y2}), std::max({y0, y1, y2}), height);
    std::uint32_t expected = 1;
    if (rows.first <= rows.last) {
      const int first = rows.first >> kBandShift, last = rows.last >> kBandShift;
      expected = static_cast<std::uint32_t>(first) | static_cast<std::uint32_t>(last) << 16;
      ++(first == last ? counts.drawn : counts.multiBand);
    } else {
      ++counts.noRows;
    }
    ASSERT_EQ(span[i], expected) << "triangle " << i << " of " << n << ", height " << height;
  }
  for (std::size_t i = n; i < n + 8; ++i) ASSERT_EQ(span[i], kUnwritten) << "past the end";
  ASSERT_EQ(nScalar, expectedScalar.size());
  for (std::size_t k = 0; k < nScalar; ++k) ASSERT_EQ(scalar[k], expectedScalar[k]);
  // The blocks' band ranges over the spans, the caller's among them (any value: here
  // random spans, empty ones included).
  for (std::size_t i = 0; i < n; ++i)
    if (span[i] == kUnwritten || (code[tris[i].x] | code[tris[i].y] | code[tris[i].z]) != 0)
      span[i] = rng() % 3 == 0 ? 1u : (rng() % 8) | (8 + rng() % 8) << 16 | (rng() & 1u) << 31;
  std::vector<int> range(2 * ((n + 63) / 64) + 2, 12345);
  blockBandsAvx2(span.data(), n, range.data());
  for (std::size_t block = 0; block < n; block += 64) {
    int lo = std::numeric_limits<std::int32_t>::max(), hi = -1;
    for (std::size_t i = block; i < std::min(n, block + 64); ++i) {
      const int first = static_cast<int>(span[i] & 0xFFFF),
                last = static_cast<int>(span[i] >> 16 & 0x7FFF);
      if (first > last) continue;
      lo = std::min(lo, first);
      hi = std::max(hi, last);
    }
    EXPECT_EQ(range[2 * (block / 64)], lo) << "block " << block / 64 << " of " << n;
    EXPECT_EQ(range[2 * (block / 64) + 1], hi) << "block " << block / 64 << " of " << n;
  }
  EXPECT_EQ(range[2 * ((n + 63) / 64)], 12345) << "past the last block";
}

TEST(BandSpansAvx2, SameSpansAsScalarFormula) {
  if (!avx2Supported()) GTEST_SKIP() << "no AVX2 on this CPU";
  std::mt19937 rng(7);
  Counts counts;
  for (const int height : {1, 7, 31, 32, 33, 1080, 16384})
    for (std::size_t n = 0; n <= 17; ++n) check(rng, 64, n, height, counts);
  for (int rep = 0; rep < 40; ++rep) check(rng, 5000, 4099, rep % 2 ? 1080 : 333, counts);
  EXPECT_GT(counts.drawn, 20000u);
  EXPECT_GT(counts.multiBand, 1000u);
  EXPECT_GT(counts.noRows, 500u);
  EXPECT_GT(counts.clipped, 1000u);
}

TEST(BandSpansAvx2, NothingDrawnGivesEmptyRange) {
  if (!avx2Supported()) GTEST_SKIP() << "no AVX2 on this CPU";
  // Three vertices on one row boundary: no pixel row between them.
  const std::vector<std::int32_t> fixedY{10 * kFixedOne, 10 * kFixedOne, 10 * kFixedOne};
  const std::vector<glm::uvec3> tris{{0, 1, 2}};
  std::uint32_t span = 0, scalar = 0;
  EXPECT_EQ(bandSpansAvx2({tris.data(), 1, fixedY.data(), 100, kBandShift}, &span, &scalar), 0u);
  EXPECT_EQ(span, 1u);
  int range[2] = {0, 0};
  blockBandsAvx2(&span, 1, range);
  EXPECT_EQ(range[0], std::numeric_limits<std::int32_t>::max());
  EXPECT_EQ(range[1], -1);
}

}  // namespace
}  // namespace phongdiff::software
