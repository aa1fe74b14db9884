#pragma once
// The float phong and gouraud shading passes in eight AVX2 lanes (BandShaderAvx2.cpp,
// compiled with -mavx2): what BandShader<float>::shade does, with the same bits. Call
// only where avx2Supported().
#include <cstdint>

#include "BandShader.hpp"
#include "phongdiff/core/Image.hpp"
#include "phongdiff/scene/RenderOptions.hpp"

namespace phongdiff::software {

void shadePhongRowsAvx2(const ShadeInputs<float>& in, scene::Interpolation interpolation, int y0,
                        int y1, const std::int32_t* winner, core::Image& image);
void shadeGouraudRowsAvx2(const ShadeInputs<float>& in, scene::Interpolation interpolation, int y0,
                          int y1, const std::int32_t* winner, core::Image& image);

}  // namespace phongdiff::software
