#include "TileRasterizerAvx2.hpp"

#include <immintrin.h>

#include <limits>

namespace phongdiff::software {

namespace {

// This file is compiled with -mavx2. Inline functions of headers (std::min, std::clamp,
// edgeValue, ...) instantiated here could be the copy the linker keeps for baseline code,
// so the few this pass needs are written here, in the unnamed namespace.
inline int minInt(int a, int b) {
  return b < a ? b : a;
}
inline int maxInt(int a, int b) {
  return a < b ? b : a;
}
inline std::int64_t positivePart(std::int64_t v) {
  return v > 0 ? v : 0;
}
inline std::int64_t negativePart(std::int64_t v) {
  return v < 0 ? v : 0;
}
// std::clamp(z, 0, 1) of libstdc++: min(max(z, 0), 1).
inline float clampDepth(float z) {
  const float m = z < 0.0f ? 0.0f : z;
  return 1.0f < m ? 1.0f : m;
}
// edgeValue(e, px, py) + e.bias - 1: >= 0 where the edge covers the pixel.
inline std::int64_t biasedValue(const EdgePlane& e, int px, int py) {
  return e.c + static_cast<std::int64_t>(e.dcdy) * (static_cast<std::int64_t>(py) << kFixedOrder) -
         static_cast<std::int64_t>(e.dcdx) * (static_cast<std::int64_t>(px) << kFixedOrder) +
         e.bias - 1;
}

// What one triangle's lanes share: its depth plane and id, broadcast, and lane i's
// column offset i. Built per triangle (no vector constant at namespace scope: its
// initialiser would run AVX2 code at start-up on any CPU).
struct Lanes {
  __m256i lane, id;
  __m256 z0, dzdx;
  float dzdy;
};

// fma(dzdx, px, z0) for the eight columns x .. x + 7: the part of planeDepth that a
// column keeps from row to row.
inline __m256 columnDepth(const Lanes& l, int x) {
  const __m256 px = _mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_set1_epi32(x), l.lane));
  return _mm256_fmadd_ps(l.dzdx, px, l.z0);
}

// planeDepth for one pixel, in this file's instructions.
inline float pixelDepth(const RasterTriangle& t, int px, int py) {
  const __m128 z =
      _mm_fmadd_ss(_mm_set_ss(t.dzdx), _mm_set_ss(static_cast<float>(px)), _mm_set_ss(t.z0));
  return _mm_cvtss_f32(_mm_fmadd_ss(_mm_set_ss(t.dzdy), _mm_set_ss(static_cast<float>(py)), z));
}

// Eight pixels (x .. x + 7, py): `draw` is -1 on the lanes that are covered and in the
// box. Depth as planeDepth computes it, fma(dzdy, py, fma(dzdx, px, z0)), clamped
// as std::clamp does (NaN stays NaN, -0 stays -0), then the LESS test. Masked loads and
// stores: only lanes in `draw` are read and only those that pass are written, so lanes
// past the box touch no memory, and a vector with no lane to draw touches none.
template <bool DepthTest>
inline void drawLanes(const Lanes& l, __m256i draw, __m256 zColumn, int x, int py, float* depthRow,
                      std::int32_t* winnerRow) {
  __m256 z =
      _mm256_fmadd_ps(_mm256_set1_ps(l.dzdy), _mm256_set1_ps(static_cast<float>(py)), zColumn);
  // maxps(a, b) is a > b ? a : b and minps(a, b) is a < b ? a : b, so this is
  // clampDepth's min(max(z, 0), 1) lane by lane, NaN and -0 included.
  z = _mm256_min_ps(_mm256_set1_ps(1.0f), _mm256_max_ps(_mm256_setzero_ps(), z));
  if (DepthTest) {
    const __m256 old = _mm256_maskload_ps(depthRow + x, draw);
    draw = _mm256_and_si256(draw, _mm256_castps_si256(_mm256_cmp_ps(z, old, _CMP_LT_OQ)));
  }
  _mm256_maskstore_ps(depthRow + x, draw, z);
  _mm256_maskstore_epi32(winnerRow + x, draw, l.id);
}

// -1 on lanes whose three biased edge values (minus one) are all >= 0, within `columns`.
inline __m256i coverage(__m256i e0, __m256i e1, __m256i e2, __m256i columns) {
  const __m256i any = _mm256_or_si256(e0, _mm256_or_si256(e1, e2));
  return _mm256_andnot_si256(_mm256_srai_epi32(any, 31), columns);
}

// Lanes i < n.
inline __m256i firstLanes(const Lanes& l, int n) {
  return _mm256_cmpgt_epi32(_mm256_set1_epi32(n), l.lane);
}

inline __m256i broadcast(std::int64_t v) {
  return _mm256_set1_epi32(static_cast<std::int32_t>(v));
}

// i * step in lane i, int32 wrapping. Added to a lane's start value, wrapping arithmetic
// gives every lane whose true value fits in int32 that value exactly (it is arithmetic
// modulo 2^32); lanes outside the box may wrap, and are masked off.
inline __m256i laneSteps(const Lanes& l, std::int64_t step) {
  return _mm256_mullo_epi32(broadcast(step), l.lane);
}

struct Edges {
  std::int64_t at[3];  // biased value minus one at the first pixel (x0, ys)
  std::int64_t sx[3], sy[3];
};

Edges edgesAt(const RasterTriangle& t, int x0, int ys) {
  Edges e{};
  for (int k = 0; k < 3; ++k) {
    e.at[k] = biasedValue(t.edge[k], x0, ys);
    e.sx[k] = -(static_cast<std::int64_t>(t.edge[k].dcdx) << kFixedOrder);
    e.sy[k] = static_cast<std::int64_t>(t.edge[k].dcdy) << kFixedOrder;
  }
  return e;
}

// The small-triangle path: a box at most 8 * Chunks pixels wide whose values fit in
// int32 (all but a few of h3's): Chunks vectors per row, no block tests and no branch per
// row (a vector with no lane to draw loads and stores nothing).
template <bool DepthTest, int Chunks>
void drawNarrow(const RasterTriangle& t, const Lanes& l, int ys, int ye, const BandTarget& b) {
  const int x0 = t.minX;
  const Edges e = edgesAt(t, x0, ys);
  __m256i columns[Chunks], v[Chunks][3];
  __m256 zColumn[Chunks];
  const __m256i sy0 = broadcast(e.sy[0]), sy1 = broadcast(e.sy[1]), sy2 = broadcast(e.sy[2]);
  for (int c = 0; c < Chunks; ++c) {
    columns[c] = firstLanes(l, t.maxX - x0 + 1 - 8 * c);
    zColumn[c] = columnDepth(l, x0 + 8 * c);
    for (int k = 0; k < 3; ++k)
      v[c][k] = _mm256_add_epi32(broadcast(e.at[k] + 8 * c * e.sx[k]), laneSteps(l, e.sx[k]));
  }
  float* depth = b.depth + static_cast<std::size_t>(ys - b.y0) * b.width;
  std::int32_t* winner = b.winner + static_cast<std::size_t>(ys - b.y0) * b.width;
  for (int py = ys; py <= ye; ++py, depth += b.width, winner += b.width)
    for (int c = 0; c < Chunks; ++c) {
      const __m256i draw = coverage(v[c][0], v[c][1], v[c][2], columns[c]);
      drawLanes<DepthTest>(l, draw, zColumn[c], x0 + 8 * c, py, depth, winner);
      v[c][0] = _mm256_add_epi32(v[c][0], sy0);
      v[c][1] = _mm256_add_epi32(v[c][1], sy1);
      v[c][2] = _mm256_add_epi32(v[c][2], sy2);
    }
}

// A w x h block pixel by pixel, in the scalar reference's int64 edge values and depth
// operations: a block whose values do not fit in int32 even where an edge crosses it
// (rare: edges thousands of pixels long), and the boxes of tiny triangles.
template <bool DepthTest>
void drawPixels(const RasterTriangle& t, std::int32_t id, int bx, int by, int w, int h,
                const BandTarget& b) {
  for (int py = by; py < by + h; ++py) {
    const std::size_t row = static_cast<std::size_t>(py - b.y0) * b.width;
    for (int px = bx; px < bx + w; ++px) {
      if ((biasedValue(t.edge[0], px, py) | biasedValue(t.edge[1], px, py) |
           biasedValue(t.edge[2], px, py)) < 0)
        continue;
      const float z = clampDepth(pixelDepth(t, px, py));
      if (DepthTest && !(z < b.depth[row + px])) continue;
      b.depth[row + px] = z;
      b.winner[row + px] = id;
    }
  }
}

// Any box: blocks of 8 x 8 pixels from the box corner, each first tested at its corners
// in int64. An edge is linear, so its extremes over a block are at corners; the corners
// of the whole 8 x 8 square are used even where the box or band ends sooner (a wider
// range, so every decision stays safe). A block where some edge's maximum is < 0 is
// skipped; an edge whose minimum is >= 0 covers the whole block and is not evaluated in
// it; with none left the block is drawn without coverage tests. The edges that cross a
// block have values between their minimum and maximum there; for a triangle that is not
// int32Edges a block whose crossing edges exceed int32 goes to drawPixels.
template <bool DepthTest>
void drawBlocks(const RasterTriangle& t, const Lanes& l, std::int32_t id, int ys, int ye,
                bool fitsInt32, const BandTarget& b) {
  constexpr std::int64_t kMin = std::numeric_limits<std::int32_t>::min();
  constexpr std::int64_t kMax = std::numeric_limits<std::int32_t>::max();
  const int x0 = t.minX, x1 = t.maxX;
  const Edges e = edgesAt(t, x0, ys);
  std::int64_t hiOffset[3], loOffset[3];
  __m256i steps[3], sy[3];
  for (int k = 0; k < 3; ++k) {
    hiOffset[k] = positivePart(7 * e.sx[k]) + positivePart(7 * e.sy[k]);
    loOffset[k] = negativePart(7 * e.sx[k]) + negativePart(7 * e.sy[k]);
    steps[k] = laneSteps(l, e.sx[k]);
    sy[k] = broadcast(e.sy[k]);
  }
  const __m256i all = _mm256_set1_epi32(-1);
  for (int by = ys; by <= ye; by += 8) {
    const int h = minInt(8, ye - by + 1);
    std::int64_t at[3];
    for (int k = 0; k < 3; ++k) at[k] = e.at[k] + (by - ys) * e.sy[k];
    for (int bx = x0; bx <= x1; bx += 8) {
      bool skip = false, fits = true, crosses[3];
      for (int k = 0; k < 3; ++k) {
        const std::int64_t hi = at[k] + hiOffset[k], lo = at[k] + loOffset[k];
        skip = skip || hi < 0;
        crosses[k] = lo < 0;
        fits = fits && (fitsInt32 || !crosses[k] || (lo >= kMin && hi <= kMax));
      }
      const int w = minInt(8, x1 - bx + 1);
      if (!skip && !fits) drawPixels<DepthTest>(t, id, bx, by, w, h, b);
      if (!skip && fits) {
        const __m256i columns = w == 8 ? all : firstLanes(l, w);
        const __m256 zColumn = columnDepth(l, bx);
        std::size_t row = static_cast<std::size_t>(by - b.y0) * b.width;
        if (!crosses[0] && !crosses[1] && !crosses[2]) {
          for (int py = by; py < by + h; ++py, row += b.width)
            drawLanes<DepthTest>(l, columns, zColumn, bx, py, b.depth + row, b.winner + row);
        } else {
          // An edge that covers the block contributes 0 (>= 0) to every lane.
          __m256i v[3], dy[3];
          for (int k = 0; k < 3; ++k) {
            v[k] =
                crosses[k] ? _mm256_add_epi32(broadcast(at[k]), steps[k]) : _mm256_setzero_si256();
            dy[k] = crosses[k] ? sy[k] : _mm256_setzero_si256();
          }
          for (int py = by; py < by + h; ++py, row += b.width) {
            const __m256i draw = coverage(v[0], v[1], v[2], columns);
            if (!_mm256_testz_si256(draw, draw))
              drawLanes<DepthTest>(l, draw, zColumn, bx, py, b.depth + row, b.winner + row);
            for (int k = 0; k < 3; ++k) v[k] = _mm256_add_epi32(v[k], dy[k]);
          }
        }
      }
      for (int k = 0; k < 3; ++k) at[k] += 8 * e.sx[k];
    }
  }
}

template <bool DepthTest>
void drawTriangle(const RasterTriangle& t, std::int32_t id, const BandTarget& b) {
  const int ys = maxInt(t.minY, b.y0), ye = minInt(t.maxY, b.y1 - 1);
  if (ys > ye) return;
  // A box of at most 2 x 2 pixels in the band (most triangles of a fine mesh; many cover
  // no sample at all): each pixel tested on its own, without building any lanes.
  if (t.maxX - t.minX < 2 && ye - ys < 2)
    return drawPixels<DepthTest>(t, id, t.minX, ys, t.maxX - t.minX + 1, ye - ys + 1, b);
  const Lanes l{_mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7), _mm256_set1_epi32(id),
                _mm256_set1_ps(t.z0), _mm256_set1_ps(t.dzdx), t.dzdy};
  const bool fitsInt32 = t.int32Edges;
  if (fitsInt32 && t.maxX - t.minX < 8)
    drawNarrow<DepthTest, 1>(t, l, ys, ye, b);
  else if (fitsInt32 && t.maxX - t.minX < 16)
    drawNarrow<DepthTest, 2>(t, l, ys, ye, b);
  else if (fitsInt32 && t.maxX - t.minX < 24)
    drawNarrow<DepthTest, 3>(t, l, ys, ye, b);
  else if (fitsInt32 && t.maxX - t.minX < 32)
    drawNarrow<DepthTest, 4>(t, l, ys, ye, b);
  else
    drawBlocks<DepthTest>(t, l, id, ys, ye, fitsInt32, b);
}

}  // namespace

void rasterizeAvx2(std::span<const RasterTriangle> tris, std::span<const std::int32_t> ids,
                   bool depthTest, const BandTarget& target) {
  for (std::size_t i = 0; i < tris.size(); ++i) {
    if (depthTest)
      drawTriangle<true>(tris[i], ids[i], target);
    else
      drawTriangle<false>(tris[i], ids[i], target);
  }
}

void drawSmallTrianglesAvx2(const SmallTriangles8& small, unsigned lanes,
                            const std::int32_t (&local)[8], bool depthTest, const BandTarget& b) {
  // Lane i's 16 sample bits at bits 16 (i & 3) of word i >> 2.
  std::uint64_t words[2] = {0, 0};
  for (int i = 0; i < 8; ++i)
    if ((lanes >> i & 1u) != 0) words[i >> 2] |= std::uint64_t{small.mask[i]} << (16 * (i & 3));
  const std::ptrdiff_t row[4] = {0, b.width, 2 * b.width, 3 * b.width};
  for (int w = 0; w < 2; ++w)
    for (std::uint64_t m = words[w]; m != 0; m &= m - 1) {
      const int bit = __builtin_ctzll(m);
      const int lane = 4 * w + (bit >> 4), j = bit & 15;
      const std::ptrdiff_t at = small.pixel[lane] + row[j >> 2] + (j & 3);
      const float z = small.z[j][lane];
      const float old = b.depth[at];
      const bool pass = !depthTest || z < old;
      b.depth[at] = pass ? z : old;
      b.winner[at] = pass ? local[lane] : b.winner[at];
    }
}

}  // namespace phongdiff::software
