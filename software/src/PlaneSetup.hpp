#pragma once
// Interpolation planes as llvmpipe builds them (lp_state_setup.c): a quantity given at
// the three set-up vertices, made linear in screen space over their window positions.
#include <array>
#include <cmath>
#include <type_traits>

namespace phongdiff::software {

// A quantity linear in screen space: its value at pixel (px, py), i.e. at the sample
// (px + 0.5, py + 0.5), is a0 + dadx * u, then + dady * v, with (u, v) the pixel relative
// to the plane's origin (PlaneSetup::origin): (px, py) itself for llvmpipe's planes. In
// float each step is a fused multiply-add, as in llvmpipe's fragment shader
// (lp_bld_interp.c: llvm.fmuladd, one FMA on a CPU with FMA3). The oracle's double planes
// round each operation instead: 2^29 times finer either way, and a library fma call per
// plane would cost it a third of its frame.
template <typename T>
struct Plane {
  T a0, dadx, dady;
  T at(T u, T v) const {
    if constexpr (std::is_same_v<T, float>) return std::fma(dady, v, std::fma(dadx, u, a0));
    return (a0 + dadx * u) + dady * v;
  }
};

// The plane through three vertex values, built as lp_state_setup.c builds it from the
// (unsnapped) window positions of the set-up vertices. relative = false: a0 refers to
// pixel (0, 0) as in llvmpipe, whose a0 = a_0 - (dadx x_0 + dady y_0) cancels and loses
// bits far from (0, 0). relative = true: the same gradients, a0 = a_0 exactly and the
// origin at vertex 0, so the error scales with the distance to vertex 0 instead.
template <typename T>
class PlaneSetup {
 public:
  PlaneSetup(const std::array<T, 3>& x, const std::array<T, 3>& y, bool relative = false)
      : relative_(relative) {
    const T dx01 = x[0] - x[1], dy01 = y[0] - y[1];
    const T dx20 = x[2] - x[0], dy20 = y[2] - y[0];
    const T ooa = T(1) / (dx01 * dy20 - dy01 * dx20);
    degenerate_ = !std::isfinite(ooa);
    dx20o_ = dx20 * ooa;
    dy20o_ = dy20 * ooa;
    dx01o_ = dx01 * ooa;
    dy01o_ = dy01 * ooa;
    x0c_ = x[0] - T(0.5);
    y0c_ = y[0] - T(0.5);
  }
  Plane<T> operator()(T a0, T a1, T a2) const {
    // Positions collinear in T although their snapped area is not: a constant, not NaN.
    if (degenerate_) return {a0, T(0), T(0)};
    const T da01 = a0 - a1, da20 = a2 - a0;
    const T dadx = da01 * dy20o_ - da20 * dy01o_;
    const T dady = da20 * dx01o_ - da01 * dx20o_;
    if (relative_) return {a0, dadx, dady};
    return {a0 - (dadx * x0c_ + dady * y0c_), dadx, dady};
  }
  // Pixel (px, py) is evaluated at (px - origin.x, py - origin.y).
  std::array<T, 2> origin() const {
    if (relative_) return {x0c_, y0c_};
    return {T(0), T(0)};
  }

 private:
  T dx20o_, dy20o_, dx01o_, dy01o_, x0c_, y0c_;
  bool degenerate_;
  bool relative_;
};

}  // namespace phongdiff::software
