#pragma once
// The float phong shading pass in eight AVX2 lanes (BandShaderAvx2.cpp, compiled with
// -mavx2): what BandShader<float>::shade does for phong, with the same bits. Call only
// where avx2Supported(). Gouraud stays scalar: its twelve plane evaluations per pixel
// cost less than gathering their coefficients (docs/simd-shading.md).
#include <cstdint>

#include "phongdiff/scene/Image.hpp"
#include "phongdiff/scene/RenderOptions.hpp"
#include "phongdiff/software/BandShader.hpp"

namespace phongdiff::software {

// Whether the gathers of the AVX2 pass can address every triangle of `in` (32-bit indices).
bool avx2CanShade(const ShadeInputs<float>& in);

void shadePhongRowsAvx2(const ShadeInputs<float>& in, scene::Interpolation interpolation, int y0,
                        int y1, const std::int32_t* winner, scene::Image& image);

}  // namespace phongdiff::software
