#pragma once
// Which kernels the software renderer runs: eight AVX2 lanes where the CPU has them, or the
// scalar reference. One choice for every stage that has lanes: the vertex transform and
// gouraud's vertex lighting, binning's band spans, the band's triangle setup and
// visibility, its winner list, the winners' interpolation planes and the shading pass
// (docs/simd-shading.md, docs/simd-visibility.md). Both give the same bits; the choice
// exists so that tests, benchmarks and bisecting can run either. A renderer takes it once,
// when it is made, and hands it to each stage; nothing reads it per frame.
namespace phongdiff::software {

enum class SimdKernel { Scalar, Avx2 };

// Whether this CPU can run the AVX2 kernels: AVX2 and FMA3 (the planes are evaluated with
// fused multiply-adds, as llvmpipe evaluates them).
bool avx2Supported();

// `kernel` where this CPU can run it, else Scalar.
SimdKernel usableSimdKernel(SimdKernel kernel);

// The kernel a renderer runs unless it is given one: AVX2 where the CPU has it, unless the
// environment variable PHONGDIFF_SHADING_KERNEL is "scalar" (read once, at the first call).
SimdKernel defaultSimdKernel();

}  // namespace phongdiff::software
