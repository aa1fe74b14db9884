// Coverage rules of the software rasterizer at the level of one set-up triangle.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numeric>
#include <random>
#include <vector>

#include "TriangleSetup.hpp"

namespace phongdiff::software {
namespace {

RasterTriangle setup(std::array<WindowVertex, 3> v, int w = 64, int h = 64) {
  RasterTriangle t;
  std::array<int, 3> order;
  EXPECT_TRUE(setupTriangle(v, w, h, t, order));
  return t;
}

std::vector<int> coverage(const RasterTriangle& t, int w, int h) {
  std::vector<int> c(static_cast<std::size_t>(w) * h, 0);
  for (int y = t.minY; y <= t.maxY; ++y)
    for (int x = t.minX; x <= t.maxX; ++x)
      c[static_cast<std::size_t>(y) * w + x] += covers(t, x, y);
  return c;
}

TEST(Snapping, RoundsHalfPixelShiftedPositionToNearestEven) {
  EXPECT_EQ(snapToFixed(0.5f), 0);  // pixel centre 0 is fixed 0
  EXPECT_EQ(snapToFixed(1.5f), 256);
  EXPECT_EQ(snapToFixed(0.0f), -128);
  // (x - 0.5) * 256 = 0.5 and 1.5 exactly: ties go to the even integer.
  EXPECT_EQ(snapToFixed(0.5f + 0.5f / 256.0f), 0);
  EXPECT_EQ(snapToFixed(0.5f + 1.5f / 256.0f), 2);
  EXPECT_EQ(snapToFixed(0.5f - 0.5f / 256.0f), 0);
}

// Window triangle (0.5,0.5) (4.5,0.5) (0.5,4.5): fixed (0,0) (1024,0) (0,1024). Its area
// is negative, so setup reorders it to (1024,0) (0,0) (0,1024); by hand:
//   edge 0 (1024,0)->(0,0):    dcdx = 0,     dcdy = 1024,  c = 0,       value 262144 py
//   edge 1 (0,0)->(0,1024):    dcdx = -1024, dcdy = 0,     c = 0,       value 262144 px
//   edge 2 (0,1024)->(1024,0): dcdx = 1024,  dcdy = -1024, c = 1048576, value 1048576 - 262144 (px
//   + py)
TEST(EdgeFunction, ValuesWorkedOutByHand) {
  RasterTriangle t;
  std::array<int, 3> order;
  ASSERT_TRUE(
      setupTriangle({{{0.5f, 0.5f, 0}, {4.5f, 0.5f, 0}, {0.5f, 4.5f, 0}}}, 64, 64, t, order));
  EXPECT_EQ(order, (std::array<int, 3>{1, 0, 2}));
  EXPECT_EQ(t.area, 1048576);
  EXPECT_EQ(t.edge[0].dcdx, 0);
  EXPECT_EQ(t.edge[0].dcdy, 1024);
  EXPECT_EQ(t.edge[1].dcdx, -1024);
  EXPECT_EQ(t.edge[2].c, 1048576);
  EXPECT_EQ(edgeValue(t.edge[0], 1, 2), 524288);
  EXPECT_EQ(edgeValue(t.edge[1], 1, 2), 262144);
  EXPECT_EQ(edgeValue(t.edge[2], 1, 2), 262144);
  // Left edge 1 owns its samples; the hypotenuse (a right edge) does not.
  EXPECT_EQ(t.edge[1].bias, 1);
  EXPECT_EQ(t.edge[2].bias, 0);
  // Horizontal edge 0 lies at the smallest framebuffer y: owned under bottom_edge_rule = 0.
  EXPECT_EQ(t.edge[0].bias, kBottomEdgeRule ? 0 : 1);
  const std::int64_t sum =
      edgeValue(t.edge[0], 3, 7) + edgeValue(t.edge[1], 3, 7) + edgeValue(t.edge[2], 3, 7);
  EXPECT_EQ(sum, t.area);
}

TEST(FillRule, SamplesOnLeftEdgeInHypotenuseOut) {
  const RasterTriangle t = setup({{{0.5f, 0.5f, 0}, {4.5f, 0.5f, 0}, {0.5f, 4.5f, 0}}});
  EXPECT_TRUE(covers(t, 0, 2));                  // on the left edge x = 0.5
  EXPECT_TRUE(covers(t, 1, 1));                  // inside
  EXPECT_FALSE(covers(t, 2, 2));                 // on the hypotenuse x + y = 5 (a right edge)
  EXPECT_FALSE(covers(t, 4, 0));                 // vertex (4.5, 0.5)
  EXPECT_FALSE(covers(t, 0, 4));                 // vertex (0.5, 4.5)
  EXPECT_EQ(covers(t, 2, 0), !kBottomEdgeRule);  // on the horizontal edge y = 0.5
  int n = 0;
  for (int c : coverage(t, 64, 64)) n += c;
  EXPECT_EQ(n, kBottomEdgeRule ? 6 : 10);  // px + py <= 3, minus the row py = 0 if not owned
}

// Square [0.5, 2.5]^2 in window coordinates as two triangles: samples lie exactly on all
// four sides. Left owns, right does not; of the horizontal sides the one at the smaller
// framebuffer y owns (bottom_edge_rule = 0), else the larger.
TEST(FillRule, PixelCentresOnAllFourSidesOfASquare) {
  const WindowVertex a{0.5f, 0.5f, 0}, b{2.5f, 0.5f, 0}, c{2.5f, 2.5f, 0}, d{0.5f, 2.5f, 0};
  const RasterTriangle t1 = setup({{a, b, c}}), t2 = setup({{a, c, d}});
  std::vector<int> cov = coverage(t1, 8, 8);
  const std::vector<int> cov2 = coverage(t2, 8, 8);
  for (std::size_t i = 0; i < cov.size(); ++i) cov[i] += cov2[i];
  const int ownedRow = kBottomEdgeRule ? 2 : 0, otherRow = kBottomEdgeRule ? 0 : 2;
  for (int x = 0; x < 8; ++x)
    for (int y = 0; y < 8; ++y) {
      const bool expected = (x == 0 || x == 1) && (y == 1 || y == ownedRow);
      EXPECT_EQ(cov[static_cast<std::size_t>(y) * 8 + x], expected ? 1 : 0)
          << "pixel " << x << "," << y << " other row " << otherRow;
    }
}

TEST(FillRule, WindingDoesNotChangeCoverage) {
  const WindowVertex a{1.3f, 0.7f, 0}, b{9.9f, 3.2f, 0}, c{4.1f, 8.6f, 0};
  EXPECT_EQ(coverage(setup({{a, b, c}}), 16, 16), coverage(setup({{a, c, b}}), 16, 16));
  EXPECT_EQ(coverage(setup({{a, b, c}}), 16, 16), coverage(setup({{b, c, a}}), 16, 16));
}

// Two triangles ABC and ABD with C and D on opposite sides of AB: no pixel is covered
// twice, and every sample on the open segment AB is covered exactly once.
TEST(Rasterizer, SharedEdgeCoveredOnce) {
  constexpr int kW = 96, kH = 96;
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> cell(8, 40), step(-4, 4), len(2, 6);
  std::uniform_real_distribution<float> jitter(-30.0f, 30.0f);
  int onEdgeChecked = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const int ax = cell(rng) + 20, ay = cell(rng) + 20;
    const int dx = step(rng), dy = step(rng), k = len(rng);
    if (dx == 0 && dy == 0) continue;
    // Half the trials put A and B on pixel centres so that samples fall on AB; the rest
    // are arbitrary positions.
    const bool exact = trial % 2 == 0;
    const WindowVertex A{ax + 0.5f + (exact ? 0.0f : jitter(rng) / 64), ay + 0.5f, 0};
    const WindowVertex B{A.x + static_cast<float>(k * dx), A.y + static_cast<float>(k * dy), 0};
    const float nx = static_cast<float>(-dy), ny = static_cast<float>(dx);  // normal of AB
    const float s1 = 3.0f + std::abs(jitter(rng)) / 3, s2 = 3.0f + std::abs(jitter(rng)) / 3;
    const float along1 = jitter(rng) / 10, along2 = jitter(rng) / 10;
    const WindowVertex C{A.x + nx * s1 + dx * along1, A.y + ny * s1 + dy * along1, 0};
    const WindowVertex D{A.x - nx * s2 + dx * along2, A.y - ny * s2 + dy * along2, 0};
    RasterTriangle t1, t2;
    std::array<int, 3> o;
    if (!setupTriangle({{A, B, C}}, kW, kH, t1, o) || !setupTriangle({{B, A, D}}, kW, kH, t2, o))
      continue;
    const std::vector<int> c1 = coverage(t1, kW, kH), c2 = coverage(t2, kW, kH);
    for (std::size_t i = 0; i < c1.size(); ++i) ASSERT_LE(c1[i] + c2[i], 1) << "trial " << trial;
    if (!exact) continue;
    const int g = std::gcd(std::abs(dx), std::abs(dy));
    for (int m = 1; m < k * g; ++m) {
      const int px = ax + m * dx / g, py = ay + m * dy / g;
      const std::size_t i = static_cast<std::size_t>(py) * kW + px;
      ASSERT_EQ(c1[i] + c2[i], 1) << "trial " << trial << " pixel " << px << "," << py;
      ++onEdgeChecked;
    }
  }
  EXPECT_GT(onEdgeChecked, 500);
}

// A mesh of jittered grid cells covering a whole framebuffer: every pixel exactly once.
TEST(Rasterizer, JitteredGridCoversEveryPixelExactlyOnce) {
  constexpr int kW = 64, kH = 48, kCells = 8;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> jitter(-2.3f, 2.3f);
  std::vector<WindowVertex> grid;
  for (int j = 0; j <= kCells; ++j)
    for (int i = 0; i <= kCells; ++i) {
      const bool border = i == 0 || j == 0 || i == kCells || j == kCells;
      const float x = (i == 0 ? -1.0f : i == kCells ? kW + 1.0f : i * kW / float(kCells));
      const float y = (j == 0 ? -1.0f : j == kCells ? kH + 1.0f : j * kH / float(kCells));
      grid.push_back({x + (border ? 0 : jitter(rng)), y + (border ? 0 : jitter(rng)), 0});
    }
  std::vector<int> count(static_cast<std::size_t>(kW) * kH, 0);
  auto draw = [&](int a, int b, int c) {
    RasterTriangle t;
    std::array<int, 3> o;
    if (!setupTriangle({{grid[a], grid[b], grid[c]}}, kW, kH, t, o)) return;
    const std::vector<int> cov = coverage(t, kW, kH);
    for (std::size_t i = 0; i < cov.size(); ++i) count[i] += cov[i];
  };
  for (int j = 0; j < kCells; ++j)
    for (int i = 0; i < kCells; ++i) {
      const int a = j * (kCells + 1) + i, b = a + 1, c = a + kCells + 1, d = c + 1;
      if ((i + j) % 2) {
        draw(a, b, d);
        draw(a, d, c);
      } else {
        draw(a, b, c);
        draw(b, d, c);
      }
    }
  for (std::size_t i = 0; i < count.size(); ++i) ASSERT_EQ(count[i], 1) << "pixel " << i;
}

TEST(Rasterizer, ZeroAreaAfterSnappingIsDropped) {
  RasterTriangle t;
  std::array<int, 3> o;
  EXPECT_FALSE(setupTriangle({{{1, 1, 0}, {5, 5, 0}, {9, 9, 0}}}, 16, 16, t, o));  // collinear
  EXPECT_FALSE(setupTriangle({{{1, 1, 0}, {1, 1, 0}, {9, 3, 0}}}, 16, 16, t, o));  // repeated
  // Distinct in float but equal after snapping to 1/256 pixel.
  EXPECT_FALSE(setupTriangle({{{1, 1, 0}, {1.0001f, 1, 0}, {1, 1.0001f, 0}}}, 16, 16, t, o));
}

TEST(Rasterizer, OffscreenTriangleIsDropped) {
  RasterTriangle t;
  std::array<int, 3> o;
  EXPECT_FALSE(setupTriangle({{{20, 1, 0}, {30, 1, 0}, {25, 9, 0}}}, 16, 16, t, o));
}

TEST(DepthPlane, ReproducesVertexDepthsAtTheirPixelCentres) {
  // Vertices on pixel centres: the plane must give their depths there.
  const RasterTriangle t =
      setup({{{2.5f, 3.5f, 0.25f}, {40.5f, 6.5f, 0.5f}, {10.5f, 30.5f, 0.75f}}});
  EXPECT_NEAR(planeDepth(t, 2, 3), 0.25f, 1e-6f);
  EXPECT_NEAR(planeDepth(t, 40, 6), 0.5f, 1e-6f);
  EXPECT_NEAR(planeDepth(t, 10, 30), 0.75f, 1e-6f);
}

TEST(DepthPlane, EvaluatedWithFusedMultiplyAddsAsLlvmpipe) {
  // dzdx = 1 + 2^-23, px = 3: the exact product 3 + 3 * 2^-23 lies halfway between two
  // floats and rounds to 3 + 2^-21, so mul-then-add with z0 = -3 gives 2^-21; one fused
  // multiply-add keeps the exact 3 * 2^-23 = 0x1.8p-22 (and + dzdy * 0 changes nothing).
  RasterTriangle t{};
  t.z0 = -3.0f;
  t.dzdx = 0x1.000002p0f;
  t.dzdy = 0.5f;
  EXPECT_EQ(planeDepth(t, 3, 0), 0x1.8p-22f);
  // The y term second: fma(dzdy, py, fma(dzdx, px, z0)) with py = 2 adds exactly 1.
  EXPECT_EQ(planeDepth(t, 3, 2), 1.0f + 0x1.8p-22f);
}

}  // namespace
}  // namespace phongdiff::software
