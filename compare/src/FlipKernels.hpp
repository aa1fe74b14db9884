#pragma once
// The per-row work of ꟻLIP behind one switch (docs/flip.md, "Speed"): an AVX2 + FMA kernel
// where the CPU has them, else the scalar one; PHONGDIFF_FLIP_KERNEL=scalar forces the scalar
// kernel. Both run the same code (FlipKernelImpl.hpp) on their lane type.
//
// A row of an image is converted to YCxCz and the edge detectors' luminance (convert), then
// filtered along the row (horizontal) into a ring slot; the column filters over the slots of
// the rows around an output row, the colour and feature differences and the error are one
// more step (vertical). Rows are padded: sample x of a row is at [pad + x], and the pad
// samples on either side repeat the row's first and last sample (the reference clamps its
// indices to the image).
namespace phongdiff::compare {

// How linear RGB becomes the [0, 1] RGB that LDR-FLIP compares.
enum class FlipTone {
  Clamp,     // LDR-FLIP: clamped to [0, 1]
  Curve,     // HDR-FLIP, ACES or Hable: scaled, the rational curve, clamped
  Reinhard,  // HDR-FLIP, Reinhard: scaled, divided by 1 + luminance, clamped
};

// Planes of a ring slot, per image (reference, then test).
enum FlipPlane { kPlaneY, kPlaneCx, kPlaneCz1, kPlaneCz2, kPlaneDx, kPlaneDdx, kPlaneGauss };
inline constexpr int kFlipPlanesPerImage = 7;
// A slot holds its planes eight columns at a time: columns 8 b .. 8 b + 7 of plane p (image i's
// plane q is p = 7 i + q) at [(14 b + p) 8 ..]. A tap of the column filters is then one run of
// 14 x 8 floats, and the 2 r + 1 taps are as many memory streams.
inline constexpr int kFlipSlotLanes = 8;
inline constexpr int flipSlotIndex(int x, int plane) {
  return ((x / kFlipSlotLanes) * 2 * kFlipPlanesPerImage + plane) * kFlipSlotLanes +
         x % kFlipSlotLanes;
}

struct FlipConvertArgs {
  const float* r;  // linear RGB, `count` samples each
  const float* g;
  const float* b;
  int count;  // a multiple of 8
  FlipTone tone;
  float scale;         // 2^exposure (Curve, Reinhard)
  const float* curve;  // 6 coefficients (Curve)
  float* y;            // outputs, `count` samples each: YCxCz and Y / 116 + 16 / 116
  float* cx;
  float* cz;
  float* luminance;
};

struct FlipHorizontalArgs {
  const float* y;  // one image's converted row, padded by `pad`
  const float* cx;
  const float* cz;
  const float* luminance;
  int pad;
  int count;  // output samples, a multiple of 8
  int spatialRadius;
  const float* fy;  // 2 spatialRadius + 1 taps each
  const float* fcx;
  const float* fcz1;
  const float* fcz2;
  int featureRadius;
  const float* gauss;  // 2 featureRadius + 1 taps each
  const float* edge;
  const float* point;
  float* slot;  // the ring slot the 7 planes go to (flipSlotIndex), of image `image` (0 or 1)
  int image;
};

struct FlipVerticalArgs {
  // rows[j], j in 0 .. 2 maxRadius: the slot of row clamp(y - maxRadius + j).
  const float* const* rows;
  int maxRadius;
  int count;  // output samples, a multiple of 8
  int spatialRadius;
  const float* fy;
  const float* fcx;
  const float* fcz1;
  const float* fcz2;
  int featureRadius;
  const float* gauss;
  const float* edge;
  const float* point;
  float cmax;    // the largest colour difference (green to blue), to the power kQc
  float pccmax;  // kPc cmax
  float* out;    // `count` errors
};

struct FlipKernels {
  const char* name;  // "avx2", "scalar"
  void (*convert)(const FlipConvertArgs&);
  void (*horizontal)(const FlipHorizontalArgs&);
  void (*vertical)(const FlipVerticalArgs&);
};

const FlipKernels& scalarFlipKernels();
const FlipKernels& avx2FlipKernels();  // only where flipAvx2Supported()
bool flipAvx2Supported();
// AVX2 + FMA where the CPU has them, unless PHONGDIFF_FLIP_KERNEL=scalar.
const FlipKernels& flipKernels();

}  // namespace phongdiff::compare
