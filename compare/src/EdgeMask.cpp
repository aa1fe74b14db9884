#include "phongdiff/compare/EdgeMask.hpp"

#include "PixelError.hpp"

namespace phongdiff::compare {

namespace {

// Max filter of half-width r along one axis (a separable square dilation).
std::vector<std::uint8_t> dilate1d(const std::vector<std::uint8_t>& in, int w, int h, int r,
                                   bool horizontal) {
  std::vector<std::uint8_t> out(in.size(), 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!in[static_cast<std::size_t>(y) * w + x]) continue;
      for (int d = -r; d <= r; ++d) {
        const int xx = horizontal ? x + d : x;
        const int yy = horizontal ? y : y + d;
        if (xx >= 0 && xx < w && yy >= 0 && yy < h) out[static_cast<std::size_t>(yy) * w + xx] = 1;
      }
    }
  }
  return out;
}

}  // namespace

std::vector<std::uint8_t> edgeExclusionMask(const core::Image& a, const core::Image& b, int px) {
  requireSameSize(a, b);
  const int w = a.width;
  const int h = a.height;
  std::vector<std::uint8_t> edge(static_cast<std::size_t>(w) * h, 0);
  if (px <= 0) return edge;
  auto differs = [&](int x0, int y0, int x1, int y1) {
    return covered(a, x0, y0) != covered(a, x1, y1) || covered(b, x0, y0) != covered(b, x1, y1);
  };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      // Mark both pixels of each differing 4-neighbour pair: the edge lies between them.
      if (x + 1 < w && differs(x, y, x + 1, y)) {
        edge[static_cast<std::size_t>(y) * w + x] = 1;
        edge[static_cast<std::size_t>(y) * w + x + 1] = 1;
      }
      if (y + 1 < h && differs(x, y, x, y + 1)) {
        edge[static_cast<std::size_t>(y) * w + x] = 1;
        edge[static_cast<std::size_t>(y + 1) * w + x] = 1;
      }
    }
  }
  if (px == 1) return edge;
  return dilate1d(dilate1d(edge, w, h, px - 1, true), w, h, px - 1, false);
}

}  // namespace phongdiff::compare
