#pragma once
// The visibility pass over one band of framebuffer rows: coverage by the edge
// functions, depth from the plane, LESS test (or none: painter), and the index of the
// winning triangle per pixel. Two kernels give the same bits (docs/rasterizer.md): the
// scalar reference here and eight AVX2 lanes (TileRasterizerAvx2.cpp), chosen by
// shadingKernel() as the shading pass is.
#include <cstdint>
#include <span>

#include "phongdiff/software/TriangleSetup.hpp"

namespace phongdiff::software {

struct BandTarget {
  int width;
  int y0, y1;            // rows [y0, y1) of the framebuffer
  float* depth;          // width * rows, row-major, framebuffer row y0 first
  std::int32_t* winner;  // index into the triangle list, -1 for none
};

class TileRasterizer {
 public:
  // Depth 1 and no winner over the whole band.
  static void clear(const BandTarget& target);
  // Draws tris[list[i]] in list order into a band cleared before; a pixel it wins gets
  // firstId + list[i] (so that triangles kept in several arrays still get one id each).
  static void rasterize(std::span<const RasterTriangle> tris, std::span<const std::uint32_t> list,
                        std::int32_t firstId, bool depthTest, const BandTarget& target);
  // The scalar reference alone, whatever the kernel switch says (tests, benchmarks).
  static void rasterizeScalar(std::span<const RasterTriangle> tris,
                              std::span<const std::uint32_t> list, std::int32_t firstId,
                              bool depthTest, const BandTarget& target);
};

// Whether every biased edge value (value + bias - 1) that a kernel steps through for t
// fits in int32, so that coverage can be evaluated in 32-bit integers from the box corner.
//
// Bound: with X, Y the extents of the snapped vertices' box (1/256 px; X is the largest
// |dcdy|, Y the largest |dcdx|), edge i's value at sample (PX, PY) is
// dcdy * (PY - y_i) - dcdx * (PX - x_i). Every sample a kernel visits, including the one
// step past the last row and column, lies in the vertex box grown by one pixel (256) on
// each side, so |PX - x_i| <= X + 256, |PY - y_i| <= Y + 256 and
//   |value| <= X (Y + 256) + Y (X + 256) = 2XY + 256 (X + Y) =: B.
// With the bias, values lie in [-B - 1, B]: int32 holds them when B <= INT32_MAX.
bool edgeValuesFitInt32(const RasterTriangle& t);

}  // namespace phongdiff::software
