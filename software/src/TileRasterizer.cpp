#include "phongdiff/software/TileRasterizer.hpp"

#include <algorithm>

namespace phongdiff::software {

namespace {

template <bool DepthTest>
void drawTriangle(const RasterTriangle& t, std::int32_t id, const BandTarget& b) {
  const int ys = std::max(t.minY, b.y0), ye = std::min(t.maxY, b.y1 - 1);
  const int x0 = t.minX, x1 = t.maxX;
  // Locals, so that the compiler need not reload them after every depth store.
  const float z0 = t.z0, dzdx = t.dzdx, dzdy = t.dzdy;
  const std::int64_t sx0 = -(static_cast<std::int64_t>(t.edge[0].dcdx) << kFixedOrder);
  const std::int64_t sx1 = -(static_cast<std::int64_t>(t.edge[1].dcdx) << kFixedOrder);
  const std::int64_t sx2 = -(static_cast<std::int64_t>(t.edge[2].dcdx) << kFixedOrder);
  const std::int64_t sy0 = static_cast<std::int64_t>(t.edge[0].dcdy) << kFixedOrder;
  const std::int64_t sy1 = static_cast<std::int64_t>(t.edge[1].dcdy) << kFixedOrder;
  const std::int64_t sy2 = static_cast<std::int64_t>(t.edge[2].dcdy) << kFixedOrder;
  // Biased values minus one at (x0, ys): the pixel is covered when all three are >= 0.
  // Integer steps are exact, so stepping gives the same values as evaluating directly.
  std::int64_t r0 = edgeValue(t.edge[0], x0, ys) + t.edge[0].bias - 1;
  std::int64_t r1 = edgeValue(t.edge[1], x0, ys) + t.edge[1].bias - 1;
  std::int64_t r2 = edgeValue(t.edge[2], x0, ys) + t.edge[2].bias - 1;
  for (int py = ys; py <= ye; ++py, r0 += sy0, r1 += sy1, r2 += sy2) {
    const std::size_t row = static_cast<std::size_t>(py - b.y0) * b.width;
    float* depth = b.depth + row;
    std::int32_t* winner = b.winner + row;
    const float zRow = static_cast<float>(py) * dzdy;
    std::int64_t e0 = r0, e1 = r1, e2 = r2;
    bool entered = false;
    for (int px = x0; px <= x1; ++px, e0 += sx0, e1 += sx1, e2 += sx2) {
      if ((e0 | e1 | e2) < 0) {
        if (entered) break;  // a triangle is convex: its row coverage is one interval
        continue;
      }
      entered = true;
      // Evaluated directly, not stepped, so the value never depends on where a band starts.
      float z = (z0 + dzdx * static_cast<float>(px)) + zRow;
      z = std::clamp(z, 0.0f, 1.0f);
      if (DepthTest && !(z < depth[px])) continue;
      depth[px] = z;
      winner[px] = id;
    }
  }
}

}  // namespace

void TileRasterizer::clear(const BandTarget& target) {
  const std::size_t n = static_cast<std::size_t>(target.y1 - target.y0) * target.width;
  std::fill(target.depth, target.depth + n, 1.0f);
  std::fill(target.winner, target.winner + n, -1);
}

void TileRasterizer::rasterize(std::span<const RasterTriangle> tris,
                               std::span<const std::uint32_t> list, std::int32_t firstId,
                               bool depthTest, const BandTarget& target) {
  for (const std::uint32_t i : list) {
    const std::int32_t id = firstId + static_cast<std::int32_t>(i);
    if (depthTest)
      drawTriangle<true>(tris[i], id, target);
    else
      drawTriangle<false>(tris[i], id, target);
  }
}

}  // namespace phongdiff::software
