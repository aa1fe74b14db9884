#pragma once
// Which kernel the float shading pass runs: eight lanes with AVX2 where the CPU has it
// (BandShaderAvx2.cpp), else the scalar reference. Both give the same bits
// (docs/simd-shading.md); the choice exists so that tests and benchmarks can run both.
// The visibility pass (TileRasterizer) follows the same switch (docs/simd-visibility.md).
namespace phongdiff::software {

enum class ShadingKernel { Scalar, Avx2 };

// Whether this CPU can run the AVX2 kernel.
bool avx2Supported();

// The kernel in use: AVX2 where supported, unless the environment variable
// PHONGDIFF_SHADING_KERNEL is "scalar" or setShadingKernel chose otherwise.
ShadingKernel shadingKernel();

// For tests and benchmarks; Avx2 where the CPU lacks it stays Scalar. Not for use while
// a frame renders.
void setShadingKernel(ShadingKernel kernel);

}  // namespace phongdiff::software
