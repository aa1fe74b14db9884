// The small lanes of the eight-lane setup (SmallTriangles8) against setupTriangle and the
// coverage and depth rules of the visibility pass, lane by lane: which lanes are small,
// their box corner (as a band index), the covered samples (bit for bit covers(), samples on edges
// and vertices included) and the depth of each (its bits), over random 1-6 pixel triangles on a
// quarter- and 1/256-pixel grid, either orientation, in and across bands, and some too large or
// with int64 edge values. Counts show that each case was reached.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>
#include <random>
#include <utility>

#include "TriangleSetup.hpp"
#include "TriangleSetupAvx2.hpp"
#include "phongdiff/software/SimdKernel.hpp"

namespace phongdiff::software {
namespace {

// The visibility pass's depth at pixel (px, py), clamped as std::clamp(z, 0, 1).
float depthAt(const RasterTriangle& t, int px, int py) {
  const float z = planeDepth(t, px, py);
  const float m = z < 0.0f ? 0.0f : z;
  return 1.0f < m ? 1.0f : m;
}

struct Counts {
  std::size_t small = 0, wide = 0, notInBand = 0, int64 = 0, covered = 0, onEdge = 0, clockwise = 0;
};

TEST(SmallTrianglesAvx2, MatchSetupAndVisibilityRules) {
  if (!avx2Supported()) GTEST_SKIP() << "no AVX2 on this CPU";
  constexpr int kWidth = 70, kHeight = 90, kBand = 32;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> corner(-3.0f, 73.0f), size(0.0f, 6.0f), depth(-0.2f, 1.2f);
  std::uniform_int_distribution<int> pick(0, 9), quarter(-8, 24);
  Counts counts;
  for (int rep = 0; rep < 300000; ++rep) {
    WindowTriangles8 in;
    std::array<std::array<WindowVertex, 3>, 8> tris;
    const float bx = corner(rng), by = corner(rng) * kHeight / kWidth;
    for (int i = 0; i < 8; ++i)
      for (int k = 0; k < 3; ++k) {
        WindowVertex& v = tris[i][k];
        const int kind = pick(rng);
        if (kind < 4) {  // a quarter-pixel grid: samples on edges and vertices
          v.x = std::floor(bx) + 0.25f * static_cast<float>(quarter(rng));
          v.y = std::floor(by) + 0.25f * static_cast<float>(quarter(rng));
        } else if (kind < 9) {
          v.x = bx + size(rng);
          v.y = by + size(rng);
        } else {  // now and then a large one: not small, or int64 edge values
          v.x = bx + size(rng) * (pick(rng) < 5 ? 20.0f : 2e5f);
          v.y = by + size(rng) * 20.0f;
        }
        v.z = pick(rng) == 0 ? (pick(rng) < 5 ? 3e38f : -3e38f) : depth(rng);
        in.x[k][i] = v.x;
        in.y[k][i] = v.y;
        in.z[k][i] = v.z;
      }
    const int count = 1 + rep % 8;
    const int y0 = kBand * (rep % 3), y1 = std::min(y0 + kBand, kHeight);
    std::array<RasterTriangle, 8> out;
    SmallTriangles8 small;
    unsigned swapped = 0;
    const unsigned accepted =
        setupTriangles8Avx2(in, count, kWidth, kHeight, out.data(), &swapped, y0, y1, small);
    for (int i = 0; i < count; ++i) {
      RasterTriangle t;
      std::array<int, 3> order;
      const bool kept = setupTriangle(tris[i], kWidth, kHeight, t, order);
      ASSERT_EQ((accepted >> i & 1u) != 0, kept) << "lane " << i;
      if (!kept) {
        ASSERT_EQ(small.lanes >> i & 1u, 0u);
        continue;
      }
      const int ys = std::max(t.minY, y0), ye = std::min(t.maxY, y1 - 1);
      const bool fits = edgeValuesFitInt32(t);
      const bool isSmall = fits && t.maxX - t.minX <= 3 && ye - ys <= 3;
      ASSERT_EQ((small.lanes >> i & 1u) != 0, isSmall) << "lane " << i << " rep " << rep;
      if (!isSmall) {
        // Not small: its RasterTriangle, as setupTriangle's.
        ++(fits ? counts.wide : counts.int64);
        const RasterTriangle& o = out[static_cast<std::size_t>(i)];
        for (int k = 0; k < 3; ++k) {
          ASSERT_EQ(o.edge[k].c, t.edge[k].c);
          ASSERT_EQ(o.edge[k].bias, t.edge[k].bias);
          ASSERT_EQ(o.edge[k].dcdx, t.edge[k].dcdx);
          ASSERT_EQ(o.edge[k].dcdy, t.edge[k].dcdy);
        }
        ASSERT_EQ(o.area, t.area);
        ASSERT_TRUE(o.minX == t.minX && o.maxX == t.maxX && o.minY == t.minY && o.maxY == t.maxY);
        ASSERT_EQ(o.int32Edges, t.int32Edges);
        for (const auto& [a, b] : {std::pair{o.z0, t.z0}, {o.dzdx, t.dzdx}, {o.dzdy, t.dzdy}})
          ASSERT_TRUE(std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b) ||
                      (a != a && b != b));
        continue;
      }
      ++counts.small;
      counts.clockwise += order[0] == 1;
      counts.notInBand += ys > ye;
      ASSERT_EQ(small.pixel[i], (ys - y0) * kWidth + t.minX);
      for (int j = 0; j < 16; ++j) {
        const int px = t.minX + (j & 3), py = ys + (j >> 2);
        const bool inBox = px <= t.maxX && py <= ye;
        const bool covered = inBox && covers(t, px, py);
        ASSERT_EQ((small.mask[i] >> j & 1u) != 0, covered)
            << "lane " << i << " sample " << j << " rep " << rep;
        if (!covered) continue;
        ++counts.covered;
        for (const EdgePlane& e : t.edge) counts.onEdge += edgeValue(e, px, py) == 0;
        ASSERT_EQ(std::bit_cast<std::uint32_t>(small.z[j][i]),
                  std::bit_cast<std::uint32_t>(depthAt(t, px, py)))
            << "lane " << i << " sample " << j;
      }
      ASSERT_EQ(small.mask[i] >> 16, 0u);
    }
  }
  EXPECT_GT(counts.small, 300000u);
  EXPECT_GT(counts.wide, 1000u);
  EXPECT_GT(counts.int64, 100u);
  EXPECT_GT(counts.notInBand, 1000u);
  EXPECT_GT(counts.covered, 100000u);
  EXPECT_GT(counts.onEdge, 3000u);
  EXPECT_GT(counts.clockwise, 10000u);
}

}  // namespace
}  // namespace phongdiff::software
