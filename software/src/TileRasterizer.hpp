#pragma once
// The visibility pass over one band of framebuffer rows: coverage by the edge
// functions, depth from the plane, LESS test (or none: painter), and the index of the
// winning triangle per pixel. Two kernels give the same bits (docs/simd-visibility.md): the
// scalar reference here and eight AVX2 lanes (TileRasterizerAvx2.cpp), chosen by the
// renderer's SimdKernel as every other stage is.
#include <cstdint>
#include <span>

#include "TriangleSetup.hpp"
#include "phongdiff/software/SimdKernel.hpp"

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
  // Draws tris[i] in order into a band cleared before; a pixel it wins gets ids[i]. Kernel
  // Avx2 only where avx2Supported().
  template <SimdKernel Kernel>
  static void rasterize(std::span<const RasterTriangle> tris, std::span<const std::int32_t> ids,
                        bool depthTest, const BandTarget& target);
};

// The scalar reference (TileRasterizer.cpp) and the lanes (TileRasterizerAvx2.cpp).
template <>
void TileRasterizer::rasterize<SimdKernel::Scalar>(std::span<const RasterTriangle> tris,
                                                   std::span<const std::int32_t> ids,
                                                   bool depthTest, const BandTarget& target);
template <>
void TileRasterizer::rasterize<SimdKernel::Avx2>(std::span<const RasterTriangle> tris,
                                                 std::span<const std::int32_t> ids, bool depthTest,
                                                 const BandTarget& target);

}  // namespace phongdiff::software
