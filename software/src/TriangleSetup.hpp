#pragma once
// llvmpipe's triangle setup (lp_setup_tri.c, lp_state_setup.c) for one triangle in
// framebuffer coordinates: vertices snapped to 1/256 pixel, int64 edge functions with
// the fill-rule bias, the pixel bounding box and the float depth plane.
#include <array>
#include <cmath>
#include <cstdint>

#include <glm/vec4.hpp>

#include "FillConvention.hpp"

namespace phongdiff::software {

// A vertex after the viewport transform: framebuffer x, y in pixels, window depth z.
struct WindowVertex {
  float x;
  float y;
  float z;
};

// Where setup needs a vertex: its window position (coverage and depth) and, in the
// shading arithmetic T, 1/w and its position for the planes, x() and y().
template <typename T>
struct ScreenVertex {
  WindowVertex window;
  T iw;
  T planeX, planeY;
  T x() const { return planeX; }
  T y() const { return planeY; }
};

// In float the planes' position is the window's own x and y (the same operations), so it
// is not stored twice: 16 bytes a vertex, one aligned load for setup and the planes.
template <>
struct ScreenVertex<float> {
  WindowVertex window;
  float iw;
  float x() const { return window.x; }
  float y() const { return window.y; }
};

// How llvmpipe's draw module rounds its viewport transform, which depends on who made the
// vertex. The vertex stage's generated code (draw_llvm.c) scales and translates with one
// llvm.fmuladd, fused on a CPU with FMA3; the clipper's C code (draw_pipe_clip.c) maps
// the vertices it creates with a rounded product, then a rounded sum. (z's scale is 0.5,
// an exact product: both give the same z.)
enum class ViewportRounding { VertexStage, Clipper };

// The viewport transform of llvmpipe's draw module: multiply by 1/w, then scale and
// translate (glViewport(0, 0, width, height), glDepthRange(0, 1)).
inline WindowVertex windowVertex(const glm::vec4& clip, int width, int height,
                                 ViewportRounding rounding) {
  const float hw = 0.5f * static_cast<float>(width), hh = 0.5f * static_cast<float>(height);
  const float sy = kFramebufferYZeroTop ? -hh : hh;
  const float iw = 1.0f / clip.w;
  const float x = clip.x * iw, y = clip.y * iw, z = clip.z * iw;
  if (rounding == ViewportRounding::VertexStage)
    return {std::fma(x, hw, hw), std::fma(y, sy, hh), std::fma(z, 0.5f, 0.5f)};
  return {x * hw + hw, y * sy + hh, z * 0.5f + 0.5f};
}

// Edge i runs from setup vertex i to i+1. At the sample of pixel (px, py), i.e. fixed
// X = px * 256, Y = py * 256, its value is c + dcdy * Y - dcdx * X (units: 1/256^2 px^2).
struct EdgePlane {
  std::int64_t c;     // without the fill-rule bias
  std::int64_t bias;  // 1 on edges that own the samples lying exactly on them, else 0
  std::int32_t dcdx;  // y_i - y_{i+1}
  std::int32_t dcdy;  // x_i - x_{i+1}
};

struct RasterTriangle {
  std::array<EdgePlane, 3> edge;
  std::int64_t area;           // sum of the three unbiased edge values, > 0
  int minX, maxX, minY, maxY;  // inclusive pixel box, clipped to the framebuffer
  float z0, dzdx, dzdy;        // the depth plane: planeDepth
  // edgeValuesFitInt32(*this), once per triangle; false (the int64 path) unless set.
  bool int32Edges = false;
};

// Depth at pixel (px, py), before the clamp to [0, 1]: the plane evaluated as llvmpipe's
// fragment shader evaluates its planes (lp_bld_interp.c), z0 + dzdx px, then + dzdy py,
// each an llvm.fmuladd, which is one fused multiply-add on a CPU with FMA3. Depth ties
// (a face drawn twice, coplanar faces) then resolve as in GL, bit for bit.
inline float planeDepth(const RasterTriangle& t, int px, int py) {
  return std::fma(t.dzdy, static_cast<float>(py), std::fma(t.dzdx, static_cast<float>(px), t.z0));
}

// Unbiased edge value of edge k at pixel (px, py); proportional to the barycentric
// weight of the vertex opposite the edge: edge 0 -> vertex 2, 1 -> 0, 2 -> 1.
inline std::int64_t edgeValue(const EdgePlane& e, int px, int py) {
  return e.c + static_cast<std::int64_t>(e.dcdy) * (static_cast<std::int64_t>(py) << kFixedOrder) -
         static_cast<std::int64_t>(e.dcdx) * (static_cast<std::int64_t>(px) << kFixedOrder);
}

// llvmpipe's coverage test: the biased value is > 0.
inline bool covers(const RasterTriangle& t, int px, int py) {
  for (const EdgePlane& e : t.edge)
    if (edgeValue(e, px, py) + e.bias <= 0) return false;
  return true;
}

// Whether every biased edge value (value + bias - 1) that the rasterizer (TileRasterizer) steps
// through for t fits in int32, so that coverage can be evaluated in 32-bit integers from the box
// corner.
//
// Bound: with X, Y the extents of the snapped vertices' box (1/256 px; X is the largest
// |dcdy|, Y the largest |dcdx|), edge i's value at sample (PX, PY) is
// dcdy * (PY - y_i) - dcdx * (PX - x_i). Every sample a kernel visits, including the one
// step past the last row and column, lies in the vertex box grown by one pixel (256) on
// each side, so |PX - x_i| <= X + 256, |PY - y_i| <= Y + 256 and
//   |value| <= X (Y + 256) + Y (X + 256) = 2XY + 256 (X + Y) =: B.
// With the bias, values lie in [-B - 1, B]: int32 holds them when B <= INT32_MAX.
bool edgeValuesFitInt32(const RasterTriangle& t);

// round((v - 0.5) * 256) in float, ties to even (cvtps2dq under the default rounding).
std::int32_t snapToFixed(float v);

// Inclusive pixel rows, none when first > last.
struct PixelRows {
  int first, last;
};

// The rows of setupTriangle's pixel box for snapped y extremes (1/256 px), clipped to the
// framebuffer's height.
PixelRows pixelRows(std::int32_t minYf, std::int32_t maxYf, int height);

// Sets up v[0..2]. Returns false when the snapped triangle has zero area or its box
// misses the width x height framebuffer. order[i] is the input vertex used as setup
// vertex i: a clockwise (negative-area) triangle is reordered (v1, v0, v2) as llvmpipe
// does with the last vertex provoking, so that every triangle has positive area.
bool setupTriangle(const std::array<WindowVertex, 3>& v, int width, int height, RasterTriangle& out,
                   std::array<int, 3>& order);

}  // namespace phongdiff::software
