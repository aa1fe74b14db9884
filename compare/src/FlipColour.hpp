#pragma once
// ꟻLIP's per-pixel colour and feature arithmetic on a lane type (FlipScalarLane.hpp,
// FlipAvx2Lane.hpp), in the reference's order of operations. Included only by the kernel
// files, inside their unnamed namespace use.
#include <cmath>

#include "FlipConstants.hpp"

namespace phongdiff::compare {

namespace {

template <class L>
struct Triple {
  typename L::Value a, b, c;
};

template <class L>
typename L::Value clamp01(typename L::Value v) {
  return L::min(L::max(v, 0.0f), 1.0f);
}

// Linear RGB to XYZ, divided by the white point.
template <class L>
Triple<L> whiteRelativeXyz(typename L::Value r, typename L::Value g, typename L::Value b) {
  using namespace flipconst;
  const auto row = [&](int i) {
    return kRgbToXyz[i][0] * r + kRgbToXyz[i][1] * g + kRgbToXyz[i][2] * b;
  };
  return {row(0) * kInverseWhite[0], row(1) * kInverseWhite[1], row(2) * kInverseWhite[2]};
}

// Linear RGB to YCxCz (the opponent space the contrast sensitivity filters work in).
template <class L>
Triple<L> linearToYcxcz(typename L::Value r, typename L::Value g, typename L::Value b) {
  const Triple<L> w = whiteRelativeXyz<L>(r, g, b);
  return {116.0f * w.b - 16.0f, 500.0f * (w.a - w.b), 200.0f * (w.b - w.c)};
}

// The filtered YCxCz back to linear RGB, clamped, to CIELAB, with the Hunt effect applied to
// a* and b* (chroma scaled by lightness / 100).
template <class L>
Triple<L> huntLab(typename L::Value y, typename L::Value cx, typename L::Value cz) {
  using namespace flipconst;
  using V = typename L::Value;
  const V yy = (y + 16.0f) / 116.0f;
  const V x = (yy + cx / 500.0f) * kWhite[0];
  const V yw = yy * kWhite[1];
  const V z = (yy - cz / 200.0f) * kWhite[2];
  const auto rgb = [&](int i) {
    return clamp01<L>(kXyzToRgb[i][0] * x + kXyzToRgb[i][1] * yw + kXyzToRgb[i][2] * z);
  };
  const Triple<L> w = whiteRelativeXyz<L>(rgb(0), rgb(1), rgb(2));
  constexpr float kDelta = 6.0f / 29.0f;
  constexpr float kDeltaCube = kDelta * kDelta * kDelta;
  constexpr float kFactor = 1.0f / (3.0f * kDelta * kDelta);
  constexpr float kTerm = 4.0f / 29.0f;
  const auto f = [&](V t) {
    return L::select(L::greater(t, kDeltaCube), L::pow(t, 1.0f / 3.0f), kFactor * t + kTerm);
  };
  const V fx = f(w.a), fy = f(w.b), fz = f(w.c);
  const V lightness = 116.0f * fy - 16.0f;
  const V hunt = 0.01f * lightness;
  return {lightness, hunt * (500.0f * (fx - fy)), hunt * (200.0f * (fy - fz))};
}

// HyAB distance of two Hunt-adjusted colours, to the power kQc, remapped to [0, 1]: [0,
// pccmax) linearly onto [0, kPt), the rest onto [kPt, 1].
template <class L>
typename L::Value colourDifference(const Triple<L>& p, const Triple<L>& q, float cmax,
                                   float pccmax) {
  using namespace flipconst;
  using V = typename L::Value;
  const V da = p.b - q.b, db = p.c - q.c;
  const V hyab = L::abs(p.a - q.a) + L::sqrt(da * da + db * db);
  const V c = L::pow(hyab, kQc);
  return L::select(L::less(c, pccmax), c * (kPt / pccmax),
                   kPt + ((c - pccmax) / (cmax - pccmax)) * (1.0f - kPt));
}

// The edge or point strengths of the two images differ by d1 and d2 (each the larger of the
// two); the feature difference is (max / sqrt 2)^kQf, and the error colour^(1 - feature).
template <class L>
typename L::Value flipError(typename L::Value colour, typename L::Value edgeDifference,
                            typename L::Value pointDifference) {
  using V = typename L::Value;
  const float normalisation = 1.0f / std::sqrt(2.0f);
  const V feature = L::sqrt(normalisation * L::max(edgeDifference, pointDifference));
  return L::pow(colour, 1.0f - feature);
}

}  // namespace

}  // namespace phongdiff::compare
