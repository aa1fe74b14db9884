#pragma once
// The visibility pass in eight AVX2 lanes (TileRasterizerAvx2.cpp, compiled with -mavx2):
// what TileRasterizer::rasterizeScalar does, with the same depth and winner bits. Call only
// where avx2Supported().
#include <cstdint>
#include <span>

#include "phongdiff/software/TileRasterizer.hpp"

namespace phongdiff::software {

void rasterizeAvx2(std::span<const RasterTriangle> tris, std::span<const std::int32_t> ids,
                   bool depthTest, const BandTarget& target);

}  // namespace phongdiff::software
