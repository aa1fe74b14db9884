#pragma once
// Lane types for the illumination model (PhongModel.hpp): the model is written once for
// a lane type L and instantiated for one float, one double or eight floats (Float8.hpp).
// Lane<L> names the lane's scalar, mask and 3-vector and holds the operations that the
// model needs besides + - * / and comparisons. For one lane they are exactly glm's
// arithmetic, so the scalar instantiations compute what the model always computed.
#include <cmath>

#include <glm/glm.hpp>

namespace phongdiff::scene {

template <typename L>
struct Lane;

template <typename T>
struct ScalarLane {
  using Scalar = T;   // the arithmetic of one lane
  using Mask = bool;  // a condition per lane
  using Vec3 = glm::vec<3, T, glm::defaultp>;

  // a where m holds, else b: instead of a branch on data, so that all lanes take one path.
  template <typename X>
  static X select(Mask m, const X& a, const X& b) {
    return m ? a : b;
  }
  static bool any(Mask m) { return m; }
  static bool all(Mask m) { return m; }
  // glm::max: (x < y) ? y : x, so a NaN x is returned.
  static T max(T x, T y) { return glm::max(x, y); }
  static T sqrt(T x) { return std::sqrt(x); }
  static T dot(const Vec3& a, const Vec3& b) { return glm::dot(a, b); }
  static Vec3 clamp01(const Vec3& v) { return glm::clamp(v, Vec3(T(0)), Vec3(T(1))); }
  // v normalised where len2 = dot(v, v) is not a normal number (PhongModel.hpp).
  static Vec3 rescaled(const Vec3& v, Mask normal, T len2);
  static T pow(T x, T n) { return std::pow(x, n); }
};

// x^n by squaring in the arithmetic of W: the same multiplications in every lane type.
template <typename W>
W powerBySquaring(W x, unsigned n) {
  W r(1.0);
  for (;;) {
    if (n & 1u) r = r * x;
    n >>= 1u;
    if (n == 0u) return r;
    x = x * x;
  }
}

template <>
struct Lane<float> : ScalarLane<float> {
  // In double and rounded once: for n <= 2^16 the product's relative error is below
  // n 2^-53 <= 2^-37, so the float result is within 0.5 ulp + 2^-37 of x^n.
  static float integerPower(float x, unsigned n) {
    return static_cast<float>(powerBySquaring<double>(x, n));
  }
};
template <>
struct Lane<double> : ScalarLane<double> {
  // No wider type: the oracle keeps std::pow, whose error is below 1 ulp.
  static double integerPower(double x, unsigned n) { return std::pow(x, static_cast<double>(n)); }
};

template <typename L>
using LaneVec3 = typename Lane<L>::Vec3;
template <typename L>
using LaneMask = typename Lane<L>::Mask;
template <typename L>
using LaneScalar = typename Lane<L>::Scalar;

}  // namespace phongdiff::scene
