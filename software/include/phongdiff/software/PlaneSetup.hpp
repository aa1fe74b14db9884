#pragma once
// Interpolation planes as llvmpipe builds them (lp_state_setup.c): a quantity given at
// the three set-up vertices, made linear in screen space over their window positions.
#include <array>
#include <cmath>

namespace phongdiff::software {

// A quantity linear in screen space: its value at pixel (px, py), i.e. at the sample
// (px + 0.5, py + 0.5), is (a0 + dadx * px) + dady * py.
template <typename T>
struct Plane {
  T a0, dadx, dady;
  T at(T px, T py) const { return (a0 + dadx * px) + dady * py; }
};

// The plane through three vertex values, built as lp_state_setup.c builds it from the
// (unsnapped) window positions of the set-up vertices.
template <typename T>
class PlaneSetup {
 public:
  PlaneSetup(const std::array<T, 3>& x, const std::array<T, 3>& y) {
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
    return {a0 - (dadx * x0c_ + dady * y0c_), dadx, dady};
  }

 private:
  T dx20o_, dy20o_, dx01o_, dy01o_, x0c_, y0c_;
  bool degenerate_;
};

}  // namespace phongdiff::software
