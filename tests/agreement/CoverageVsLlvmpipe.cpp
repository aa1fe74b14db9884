// The software rasterizer's coverage against llvmpipe's, pixel by pixel, on
// random triangles: many with vertices on the 1/4-pixel grid so that pixel
// centres fall exactly on edges (the fill rule decides), many reaching past the
// viewport (the clipper decides). The expected figure is 0 mismatched pixels.
#include <gtest/gtest.h>

#include <random>

#include "Clipper.hpp"
#include "TriangleSetup.hpp"
#include "phongdiff/gl_reference/GlProbe.hpp"

namespace phongdiff {
namespace {

constexpr int kW = 24, kH = 20;

// Coverage of one window-space triangle by the software path: NDC, Mesa-order
// clipping against the frustum, viewport transform, fixed-point setup, fill rule.
std::vector<bool> softwareCoverage(const std::array<glm::dvec2, 3>& win) {
  std::array<software::ClipVertex<float>, software::kMaxClipVertices> poly{};
  std::uint32_t planes = 0;
  for (int k = 0; k < 3; ++k) {
    const glm::vec2 ndc(win[k].x / kW * 2.0 - 1.0, win[k].y / kH * 2.0 - 1.0);
    poly[k].clip = poly[k].clipT = glm::vec4(ndc.x, ndc.y, 0.0f, 1.0f);
    planes |= software::outcode(poly[k].clip);
  }
  const int n = planes ? software::clipPolygon(poly, 3, planes, false) : 3;
  std::vector<bool> covered(kW * kH, false);
  const float hw = 0.5f * kW, hh = 0.5f * kH;
  for (int i = 2; i < n; ++i) {
    std::array<software::WindowVertex, 3> v;
    const int idx[3] = {i - 1, i, 0};
    for (int k = 0; k < 3; ++k) {
      const glm::vec4 c = poly[idx[k]].clip;
      const float iw = 1.0f / c.w;
      v[k] = {c.x * iw * hw + hw, c.y * iw * hh + hh, 0.5f};
    }
    software::RasterTriangle r;
    std::array<int, 3> order;
    if (!software::setupTriangle(v, kW, kH, r, order)) continue;
    for (int y = r.minY; y <= r.maxY; ++y)
      for (int x = r.minX; x <= r.maxX; ++x)
        if (software::covers(r, x, y)) covered[y * kW + x] = true;
  }
  return covered;
}

struct ProbeTotals {
  long mismatched = 0, covered = 0;
  int trianglesWithMismatch = 0;
};

ProbeTotals compareRandomTriangles(bool onQuarterGrid, unsigned seed, int count) {
  static gl_reference::GlProbe probe;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(-3, kW + 3), uy(-3, kH + 3);
  std::uniform_int_distribution<int> gx(-8, (kW + 2) * 4), gy(-8, (kH + 2) * 4);
  ProbeTotals t;
  for (int i = 0; i < count; ++i) {
    std::array<glm::dvec2, 3> win;
    for (auto& p : win)
      p = onQuarterGrid ? glm::dvec2(gx(rng) * 0.25 + 0.5, gy(rng) * 0.25 + 0.5)
                        : glm::dvec2(ux(rng), uy(rng));
    const std::vector<bool> gl = probe.coverage(kW, kH, win);
    const std::vector<bool> sw = softwareCoverage(win);
    long m = 0;
    for (int p = 0; p < kW * kH; ++p) {
      m += gl[p] != sw[p];
      t.covered += gl[p];
    }
    t.mismatched += m;
    t.trianglesWithMismatch += m > 0;
  }
  return t;
}

TEST(CoverageVsLlvmpipe, RandomTrianglesCoverTheSamePixels) {
  const ProbeTotals t = compareRandomTriangles(false, 99, 1000);
  EXPECT_GT(t.covered, 20000) << "the probe must exercise real coverage";
  EXPECT_EQ(t.mismatched, 0) << t.trianglesWithMismatch << " triangles differ";
}

TEST(CoverageVsLlvmpipe, EdgesThroughPixelCentresFollowTheSameFillRule) {
  const ProbeTotals t = compareRandomTriangles(true, 7, 1000);
  EXPECT_GT(t.covered, 20000);
  EXPECT_EQ(t.mismatched, 0) << t.trianglesWithMismatch << " triangles differ";
}

}  // namespace
}  // namespace phongdiff
