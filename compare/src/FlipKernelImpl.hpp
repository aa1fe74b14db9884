#pragma once
// The three row kernels of ꟻLIP (FlipKernels.hpp) for one lane type L; FlipKernelScalar.cpp
// and FlipKernelAvx2.cpp instantiate them. Every loop runs over whole lanes: the rows are
// padded to a multiple of 8 samples, so no lane needs a mask.
#include "FlipColour.hpp"
#include "FlipKernels.hpp"

namespace phongdiff::compare {

namespace {

template <class L, FlipTone kTone>
void convertRow(const FlipConvertArgs& a) {
  using V = typename L::Value;
  using namespace flipconst;
  for (int x = 0; x < a.count; x += L::kWidth) {
    V r = L::load(a.r + x), g = L::load(a.g + x), b = L::load(a.b + x);
    if constexpr (kTone == FlipTone::Curve) {
      const float* t = a.curve;
      const auto curve = [t](V v) {
        return ((v * v) * t[0] + v * t[1] + t[2]) / ((v * v) * t[3] + v * t[4] + t[5]);
      };
      r = curve(r * a.scale);
      g = curve(g * a.scale);
      b = curve(b * a.scale);
    } else if constexpr (kTone == FlipTone::Reinhard) {
      r = r * a.scale;
      g = g * a.scale;
      b = b * a.scale;
      const V factor = 1.0f / (1.0f + (kLuminance[0] * r + kLuminance[1] * g + kLuminance[2] * b));
      r = r * factor;
      g = g * factor;
      b = b * factor;
    }
    const Triple<L> ycc = linearToYcxcz<L>(clamp01<L>(r), clamp01<L>(g), clamp01<L>(b));
    L::store(a.y + x, ycc.a);
    L::store(a.cx + x, ycc.b);
    L::store(a.cz + x, ycc.c);
    L::store(a.luminance + x, ycc.a * (1.0f / 116.0f) + 16.0f / 116.0f);
  }
}

template <class L>
void convert(const FlipConvertArgs& a) {
  switch (a.tone) {
    case FlipTone::Clamp:
      return convertRow<L, FlipTone::Clamp>(a);
    case FlipTone::Curve:
      return convertRow<L, FlipTone::Curve>(a);
    case FlipTone::Reinhard:
      return convertRow<L, FlipTone::Reinhard>(a);
  }
}

// Along the row: the colour filters over 2 spatialRadius + 1 samples, the feature filters over
// 2 featureRadius + 1 samples of the luminance, each tap in order from the left.
template <class L>
void horizontal(const FlipHorizontalArgs& a) {
  using V = typename L::Value;
  for (int x = 0; x < a.count; x += L::kWidth) {
    float* out = a.slot + flipSlotIndex(x, a.image * kFlipPlanesPerImage);
    const auto put = [out](int p, V v) { L::store(out + p * kFlipSlotLanes, v); };
    const int c0 = a.pad + x - a.spatialRadius;
    V y = 0.0f, cx = 0.0f, cz1 = 0.0f, cz2 = 0.0f;
    for (int k = 0; k <= 2 * a.spatialRadius; ++k) {
      const V cz = L::load(a.cz + c0 + k);
      y = L::mulAdd(a.fy[k], L::load(a.y + c0 + k), y);
      cx = L::mulAdd(a.fcx[k], L::load(a.cx + c0 + k), cx);
      cz1 = L::mulAdd(a.fcz1[k], cz, cz1);
      cz2 = L::mulAdd(a.fcz2[k], cz, cz2);
    }
    put(kPlaneY, y);
    put(kPlaneCx, cx);
    put(kPlaneCz1, cz1);
    put(kPlaneCz2, cz2);
    const int f0 = a.pad + x - a.featureRadius;
    V dx = 0.0f, ddx = 0.0f, gauss = 0.0f;
    for (int k = 0; k <= 2 * a.featureRadius; ++k) {
      const V v = L::load(a.luminance + f0 + k);
      dx = L::mulAdd(a.edge[k], v, dx);
      ddx = L::mulAdd(a.point[k], v, ddx);
      gauss = L::mulAdd(a.gauss[k], v, gauss);
    }
    put(kPlaneDx, dx);
    put(kPlaneDdx, ddx);
    put(kPlaneGauss, gauss);
  }
}

template <class L>
struct Filtered {
  typename L::Value y, cx, cz, dx, ddx, dy, ddy;
};

// Down the column: the filtered values of both images at samples x .. x + lanes - 1. A slot
// keeps the 14 planes of eight columns together (flipSlotIndex), so that a tap is one short
// run of memory and the taps are 2 r + 1 streams, not 14 times as many.
template <class L>
void filterColumns(const FlipVerticalArgs& a, int x, Filtered<L> (&f)[2]) {
  using V = typename L::Value;
  const int base = flipSlotIndex(x, 0);
  const auto plane = [&](const float* slot, int image, int p) {
    return L::load(slot + base + (image * kFlipPlanesPerImage + p) * kFlipSlotLanes);
  };
  V y[2] = {0.0f, 0.0f}, cx[2] = {0.0f, 0.0f}, cz1[2] = {0.0f, 0.0f}, cz2[2] = {0.0f, 0.0f};
  const int s0 = a.maxRadius - a.spatialRadius;
  for (int k = 0; k <= 2 * a.spatialRadius; ++k) {
    const float* slot = a.rows[s0 + k];
    for (int i = 0; i < 2; ++i) {
      y[i] = L::mulAdd(a.fy[k], plane(slot, i, kPlaneY), y[i]);
      cx[i] = L::mulAdd(a.fcx[k], plane(slot, i, kPlaneCx), cx[i]);
      cz1[i] = L::mulAdd(a.fcz1[k], plane(slot, i, kPlaneCz1), cz1[i]);
      cz2[i] = L::mulAdd(a.fcz2[k], plane(slot, i, kPlaneCz2), cz2[i]);
    }
  }
  V dx[2] = {0.0f, 0.0f}, ddx[2] = {0.0f, 0.0f}, dy[2] = {0.0f, 0.0f}, ddy[2] = {0.0f, 0.0f};
  const int f0 = a.maxRadius - a.featureRadius;
  for (int k = 0; k <= 2 * a.featureRadius; ++k) {
    const float* slot = a.rows[f0 + k];
    for (int i = 0; i < 2; ++i) {
      const V gauss = plane(slot, i, kPlaneGauss);
      dx[i] = L::mulAdd(a.gauss[k], plane(slot, i, kPlaneDx), dx[i]);
      ddx[i] = L::mulAdd(a.gauss[k], plane(slot, i, kPlaneDdx), ddx[i]);
      dy[i] = L::mulAdd(a.edge[k], gauss, dy[i]);
      ddy[i] = L::mulAdd(a.point[k], gauss, ddy[i]);
    }
  }
  for (int i = 0; i < 2; ++i) f[i] = {y[i], cx[i], cz1[i] + cz2[i], dx[i], ddx[i], dy[i], ddy[i]};
}

template <class L>
void vertical(const FlipVerticalArgs& a) {
  using V = typename L::Value;
  for (int x = 0; x < a.count; x += L::kWidth) {
    Filtered<L> f[2];
    filterColumns<L>(a, x, f);
    const Triple<L> reference = huntLab<L>(f[0].y, f[0].cx, f[0].cz);
    const Triple<L> test = huntLab<L>(f[1].y, f[1].cx, f[1].cz);
    const V colour = colourDifference<L>(reference, test, a.cmax, a.pccmax);
    const auto length = [](V u, V v) { return L::sqrt(u * u + v * v); };
    const V edge = L::abs(length(f[0].dx, f[0].dy) - length(f[1].dx, f[1].dy));
    const V point = L::abs(length(f[0].ddx, f[0].ddy) - length(f[1].ddx, f[1].ddy));
    L::store(a.out + x, flipError<L>(colour, edge, point));
  }
}

template <class L>
const FlipKernels& kernelsFor(const char* name) {
  static const FlipKernels kKernels{name, &convert<L>, &horizontal<L>, &vertical<L>};
  return kKernels;
}

}  // namespace

}  // namespace phongdiff::compare
