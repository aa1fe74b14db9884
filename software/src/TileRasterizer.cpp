#include "TileRasterizer.hpp"

#include <algorithm>

#include "TileRasterizerAvx2.hpp"

namespace phongdiff::software {

namespace {

// The scalar reference. Edge values in Edge: int32 where t.int32Edges (every value
// stepped through, one past the last row and column included, is in range), else int64.
// Integer steps are exact, so stepping from the box corner gives the values of edgeValue.
template <bool DepthTest, typename Edge>
void drawTriangle(const RasterTriangle& t, std::int32_t id, const BandTarget& b) {
  const int ys = std::max(t.minY, b.y0), ye = std::min(t.maxY, b.y1 - 1);
  const int x0 = t.minX, x1 = t.maxX;
  auto step = [](std::int64_t v) { return static_cast<Edge>(v << kFixedOrder); };
  const Edge sx0 = step(-static_cast<std::int64_t>(t.edge[0].dcdx));
  const Edge sx1 = step(-static_cast<std::int64_t>(t.edge[1].dcdx));
  const Edge sx2 = step(-static_cast<std::int64_t>(t.edge[2].dcdx));
  const Edge sy0 = step(t.edge[0].dcdy), sy1 = step(t.edge[1].dcdy), sy2 = step(t.edge[2].dcdy);
  // Biased values minus one at (x0, ys): the pixel is covered when all three are >= 0.
  Edge r0 = static_cast<Edge>(edgeValue(t.edge[0], x0, ys) + t.edge[0].bias - 1);
  Edge r1 = static_cast<Edge>(edgeValue(t.edge[1], x0, ys) + t.edge[1].bias - 1);
  Edge r2 = static_cast<Edge>(edgeValue(t.edge[2], x0, ys) + t.edge[2].bias - 1);
  for (int py = ys; py <= ye; ++py, r0 += sy0, r1 += sy1, r2 += sy2) {
    const std::size_t row = static_cast<std::size_t>(py - b.y0) * b.width;
    float* depth = b.depth + row;
    std::int32_t* winner = b.winner + row;
    Edge e0 = r0, e1 = r1, e2 = r2;
    bool entered = false;
    for (int px = x0; px <= x1; ++px, e0 += sx0, e1 += sx1, e2 += sx2) {
      if ((e0 | e1 | e2) < 0) {
        if (entered) break;  // a triangle is convex: its row coverage is one interval
        continue;
      }
      entered = true;
      // Evaluated directly, not stepped, so the value never depends on where a band starts.
      const float z = std::clamp(planeDepth(t, px, py), 0.0f, 1.0f);
      if (DepthTest && !(z < depth[px])) continue;
      depth[px] = z;
      winner[px] = id;
    }
  }
}

template <bool DepthTest>
void drawScalar(const RasterTriangle& t, std::int32_t id, const BandTarget& b) {
  if (t.int32Edges)
    drawTriangle<DepthTest, std::int32_t>(t, id, b);
  else
    drawTriangle<DepthTest, std::int64_t>(t, id, b);
}

}  // namespace

void TileRasterizer::clear(const BandTarget& target) {
  const std::size_t n = static_cast<std::size_t>(target.y1 - target.y0) * target.width;
  std::fill(target.depth, target.depth + n, 1.0f);
  std::fill(target.winner, target.winner + n, -1);
}

template <>
void TileRasterizer::rasterize<SimdKernel::Avx2>(std::span<const RasterTriangle> tris,
                                                 std::span<const std::int32_t> ids, bool depthTest,
                                                 const BandTarget& target) {
  rasterizeAvx2(tris, ids, depthTest, target);
}

template <>
void TileRasterizer::rasterize<SimdKernel::Scalar>(std::span<const RasterTriangle> tris,
                                                   std::span<const std::int32_t> ids,
                                                   bool depthTest, const BandTarget& target) {
  for (std::size_t i = 0; i < tris.size(); ++i) {
    if (depthTest)
      drawScalar<true>(tris[i], ids[i], target);
    else
      drawScalar<false>(tris[i], ids[i], target);
  }
}

}  // namespace phongdiff::software
