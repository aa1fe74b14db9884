#include "TriangleSetup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace phongdiff::software {

std::int32_t snapToFixed(float v) {
  // Two float operations, each rounded, then round-half-even to an integer.
  const float shifted = v - 0.5f;
  const float scaled = shifted * static_cast<float>(kFixedOne);
  return static_cast<std::int32_t>(std::lrint(scaled));
}

namespace {

// The fill-rule bias of lp_setup_tri.c: left edges (dcdx < 0) own their samples; a
// horizontal edge owns them when it is a top edge in y_fb (bottom_edge_rule = 0) or a
// bottom edge in y_fb (bottom_edge_rule = 1).
std::int64_t fillBias(std::int32_t dcdx, std::int32_t dcdy) {
  if (dcdx < 0) return 1;
  if (dcdx == 0) return (kBottomEdgeRule ? dcdy < 0 : dcdy > 0) ? 1 : 0;
  return 0;
}

}  // namespace

bool edgeValuesFitInt32(const RasterTriangle& t) {
  std::int64_t x = 0, y = 0;
  for (const EdgePlane& e : t.edge) {
    x = std::max(x, std::abs(static_cast<std::int64_t>(e.dcdy)));
    y = std::max(y, std::abs(static_cast<std::int64_t>(e.dcdx)));
  }
  // Each is < 2^32, so 2xy could overflow int64; beyond 2^23 the term 256 x alone exceeds
  // the bound.
  constexpr std::int64_t kLimit = std::numeric_limits<std::int32_t>::max();
  if (x > kLimit / kFixedOne || y > kLimit / kFixedOne) return false;
  return 2 * x * y + kFixedOne * (x + y) <= kLimit;
}

PixelRows pixelRows(std::int32_t minYf, std::int32_t maxYf, int height) {
  // y rounding follows the edge rule, as llvmpipe computes the box (max exclusive).
  const int adj = kBottomEdgeRule ? 1 : 0;
  return {std::max((minYf + adj) >> kFixedOrder, 0),
          std::min((maxYf - 1 + adj) >> kFixedOrder, height - 1)};
}

namespace {

// Twice the signed area of the snapped triangle (1/256^2 px^2).
std::int64_t snappedArea(const std::array<std::int32_t, 3>& x,
                         const std::array<std::int32_t, 3>& y) {
  const std::int64_t dx01 = x[0] - x[1], dy01 = y[0] - y[1];
  const std::int64_t dx20 = x[2] - x[0], dy20 = y[2] - y[0];
  return dx01 * dy20 - dx20 * dy01;
}

}  // namespace

bool setupTriangle(const std::array<WindowVertex, 3>& v, int width, int height, RasterTriangle& out,
                   std::array<int, 3>& order) {
  std::array<std::int32_t, 3> x{}, y{};
  for (int i = 0; i < 3; ++i) {
    x[i] = snapToFixed(v[i].x);
    y[i] = snapToFixed(v[i].y);
  }
  std::int64_t a = snappedArea(x, y);
  if (a == 0) return false;
  order = {0, 1, 2};
  if (a < 0) {
    order = {1, 0, 2};
    std::swap(x[0], x[1]);
    std::swap(y[0], y[1]);
    a = -a;
  }
  out.area = a;

  // Pixel box as llvmpipe computes it (max exclusive).
  const std::int32_t minXf = std::min({x[0], x[1], x[2]}), maxXf = std::max({x[0], x[1], x[2]});
  const PixelRows rows =
      pixelRows(std::min({y[0], y[1], y[2]}), std::max({y[0], y[1], y[2]}), height);
  out.minX = std::max(minXf >> kFixedOrder, 0);
  out.maxX = std::min((maxXf - 1) >> kFixedOrder, width - 1);
  out.minY = rows.first;
  out.maxY = rows.last;
  if (out.minX > out.maxX || out.minY > out.maxY) return false;

  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    EdgePlane& e = out.edge[i];
    e.dcdx = y[i] - y[j];
    e.dcdy = x[i] - x[j];
    e.c = static_cast<std::int64_t>(e.dcdx) * x[i] - static_cast<std::int64_t>(e.dcdy) * y[i];
    e.bias = fillBias(e.dcdx, e.dcdy);
  }
  out.int32Edges = edgeValuesFitInt32(out);

  // Depth plane from the unsnapped float positions, in the order and float arithmetic
  // of lp_state_setup.c (a0 refers to pixel (0, 0), whose sample is at (0.5, 0.5)).
  const WindowVertex& p0 = v[order[0]];
  const WindowVertex& p1 = v[order[1]];
  const WindowVertex& p2 = v[order[2]];
  const float dx01 = p0.x - p1.x, dy01 = p0.y - p1.y;
  const float dx20 = p2.x - p0.x, dy20 = p2.y - p0.y;
  const float ooa = 1.0f / (dx01 * dy20 - dy01 * dx20);
  const float dx20o = dx20 * ooa, dy20o = dy20 * ooa, dx01o = dx01 * ooa, dy01o = dy01 * ooa;
  const float dz01 = p0.z - p1.z, dz20 = p2.z - p0.z;
  out.dzdx = dz01 * dy20o - dz20 * dy01o;
  out.dzdy = dz20 * dx01o - dz01 * dx20o;
  const float x0c = p0.x - 0.5f, y0c = p0.y - 0.5f;
  out.z0 = p0.z - (out.dzdx * x0c + out.dzdy * y0c);
  if (!std::isfinite(out.z0) || !std::isfinite(out.dzdx) || !std::isfinite(out.dzdy)) {
    // Snapped area > 0 but the float area vanished: fall back to a constant depth.
    out.dzdx = out.dzdy = 0.0f;
    out.z0 = (p0.z + p1.z + p2.z) / 3.0f;
  }
  return true;
}

}  // namespace phongdiff::software
