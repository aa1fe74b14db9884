#pragma once
// The visibility pass in eight AVX2 lanes (TileRasterizerAvx2.cpp, compiled with -mavx2):
// what TileRasterizer::rasterize<SimdKernel::Scalar> does, with the same depth and winner bits.
// Call only where avx2Supported().
#include <cstdint>
#include <span>

#include "TileRasterizer.hpp"
#include "TriangleSetupAvx2.hpp"

namespace phongdiff::software {

void rasterizeAvx2(std::span<const RasterTriangle> tris, std::span<const std::int32_t> ids,
                   bool depthTest, const BandTarget& target);

// The small lanes of a group set in `lanes` (SmallTriangles8), in lane order, lane i as the
// band's triangle local[i] (what the winner buffer holds), drawn as rasterizeAvx2 would
// draw their RasterTriangles: their covered samples one after another in scalar loads and
// stores (which the next triangle's loads of the same pixels are forwarded from), with no
// branch on depth and one loop for them all.
void drawSmallTrianglesAvx2(const SmallTriangles8& small, unsigned lanes,
                            const std::int32_t (&local)[8], bool depthTest,
                            const BandTarget& target);

}  // namespace phongdiff::software
