#pragma once
// Eight float lanes in one AVX2 register, the lane type of the vector shading pass.
// Only for code compiled with -mavx2 and called after a runtime check of the CPU
// (software/src/SimdKernel.cpp). Every operation rounds each lane exactly as the
// scalar float operation does (no FMA, division and sqrt correctly rounded, glm's max
// and min), so phongShadeLanes<Float8> gives the bits of phongShadeLanes<float> per lane.
// The types are in an unnamed namespace: what a translation unit instantiates with them
// stays in it, so no AVX2 code can stand in for an inline function of baseline code.
#if !defined(__AVX2__)
#error "Float8.hpp needs -mavx2"
#endif
#include <immintrin.h>

#include <glm/glm.hpp>

#include "phongdiff/scene/Lanes.hpp"
#include "phongdiff/scene/ScalarLaneRules.hpp"

namespace phongdiff::scene {

namespace {

struct Mask8 {
  __m256 m;  // all bits set in a lane where the condition holds
};
inline Mask8 operator&&(Mask8 a, Mask8 b) {
  return {_mm256_and_ps(a.m, b.m)};
}
inline Mask8 operator||(Mask8 a, Mask8 b) {
  return {_mm256_or_ps(a.m, b.m)};
}
inline Mask8 operator||(Mask8 a, bool b) {
  return b ? Mask8{_mm256_castsi256_ps(_mm256_set1_epi32(-1))} : a;
}

struct Float8 {
  __m256 v;
  Float8() = default;
  Float8(float x) : v(_mm256_set1_ps(x)) {}  // NOLINT: a uniform value in every lane
  explicit Float8(__m256 x) : v(x) {}
  static Float8 load(const float* p) { return Float8(_mm256_loadu_ps(p)); }
  void store(float* p) const { _mm256_storeu_ps(p, v); }
};
inline Float8 operator+(Float8 a, Float8 b) {
  return Float8(_mm256_add_ps(a.v, b.v));
}
inline Float8 operator-(Float8 a, Float8 b) {
  return Float8(_mm256_sub_ps(a.v, b.v));
}
inline Float8 operator*(Float8 a, Float8 b) {
  return Float8(_mm256_mul_ps(a.v, b.v));
}
inline Float8 operator/(Float8 a, Float8 b) {
  return Float8(_mm256_div_ps(a.v, b.v));
}
// Ordered comparisons as in C++: false where a lane is NaN (!= is true there).
inline Mask8 operator<(Float8 a, Float8 b) {
  return {_mm256_cmp_ps(a.v, b.v, _CMP_LT_OQ)};
}
inline Mask8 operator>(Float8 a, Float8 b) {
  return {_mm256_cmp_ps(a.v, b.v, _CMP_GT_OQ)};
}
inline Mask8 operator<=(Float8 a, Float8 b) {
  return {_mm256_cmp_ps(a.v, b.v, _CMP_LE_OQ)};
}
inline Mask8 operator>=(Float8 a, Float8 b) {
  return {_mm256_cmp_ps(a.v, b.v, _CMP_GE_OQ)};
}
inline Mask8 operator!=(Float8 a, Float8 b) {
  return {_mm256_cmp_ps(a.v, b.v, _CMP_NEQ_UQ)};
}

// The lanes' 3-vector, component-wise as glm's vec3.
struct Vec3x8 {
  Float8 x, y, z;
  Vec3x8() = default;
  explicit Vec3x8(Float8 s) : x(s), y(s), z(s) {}
  Vec3x8(Float8 xs, Float8 ys, Float8 zs) : x(xs), y(ys), z(zs) {}
  explicit Vec3x8(const glm::vec3& u) : x(u.x), y(u.y), z(u.z) {}
};
inline Vec3x8 operator+(const Vec3x8& a, const Vec3x8& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline Vec3x8 operator-(const Vec3x8& a, const Vec3x8& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vec3x8 operator*(const Vec3x8& a, const Vec3x8& b) {
  return {a.x * b.x, a.y * b.y, a.z * b.z};
}
inline Vec3x8 operator*(Float8 s, const Vec3x8& a) {
  return {s * a.x, s * a.y, s * a.z};
}
inline Vec3x8 operator*(const Vec3x8& a, Float8 s) {
  return {a.x * s, a.y * s, a.z * s};
}
inline Vec3x8 operator/(const Vec3x8& a, Float8 s) {
  return {a.x / s, a.y / s, a.z / s};
}

// Eight doubles (two registers): the wider type of Lane<Float8>::integerPower.
struct Double8 {
  __m256d lo, hi;
  explicit Double8(double x) : lo(_mm256_set1_pd(x)), hi(lo) {}
  Double8(__m256d l, __m256d h) : lo(l), hi(h) {}
};
inline Double8 operator*(const Double8& a, const Double8& b) {
  return {_mm256_mul_pd(a.lo, b.lo), _mm256_mul_pd(a.hi, b.hi)};
}

}  // namespace

template <>
struct Lane<Float8> {
  using Scalar = float;
  using Mask = Mask8;
  using Vec3 = Vec3x8;

  static Float8 select(Mask8 m, Float8 a, Float8 b) {
    return Float8(_mm256_blendv_ps(b.v, a.v, m.m));
  }
  static Vec3x8 select(Mask8 m, const Vec3x8& a, const Vec3x8& b) {
    return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
  }
  static bool any(Mask8 m) { return _mm256_movemask_ps(m.m) != 0; }
  static bool all(Mask8 m) { return _mm256_movemask_ps(m.m) == 0xff; }
  // maxps(y, x) is y > x ? y : x, i.e. glm's (x < y) ? y : x, NaN included.
  static Float8 max(Float8 x, Float8 y) { return Float8(_mm256_max_ps(y.v, x.v)); }
  static Float8 min(Float8 x, Float8 y) { return Float8(_mm256_min_ps(y.v, x.v)); }
  static Float8 sqrt(Float8 x) { return Float8(_mm256_sqrt_ps(x.v)); }
  static Float8 dot(const Vec3x8& a, const Vec3x8& b) {
    return (a.x * b.x + a.y * b.y) + a.z * b.z;  // glm: (x + y) + z
  }
  static Vec3x8 clamp01(const Vec3x8& v) {  // glm: min(max(v, 0), 1)
    return {min(max(v.x, 0.0f), 1.0f), min(max(v.y, 0.0f), 1.0f), min(max(v.z, 0.0f), 1.0f)};
  }
  static Vec3x8 rescaled(const Vec3x8& v, Mask8 normal, Float8 len2) {
    Vec3x8 r = v / sqrt(len2);
    alignas(32) float x[8], y[8], z[8];
    r.x.store(x);
    r.y.store(y);
    r.z.store(z);
    alignas(32) float vx[8], vy[8], vz[8];
    v.x.store(vx);
    v.y.store(vy);
    v.z.store(vz);
    const int direct = _mm256_movemask_ps(normal.m);
    for (int i = 0; i < 8; ++i) {
      if (direct & (1 << i)) continue;
      const glm::vec3 u = safeNormalizeForLane(glm::vec3(vx[i], vy[i], vz[i]));
      x[i] = u.x;
      y[i] = u.y;
      z[i] = u.z;
    }
    return {Float8::load(x), Float8::load(y), Float8::load(z)};
  }
  static Float8 integerPower(Float8 x, unsigned n) {
    const Double8 wide(_mm256_cvtps_pd(_mm256_castps256_ps128(x.v)),
                       _mm256_cvtps_pd(_mm256_extractf128_ps(x.v, 1)));
    const Double8 p = powerBySquaring(wide, n);
    return Float8(_mm256_set_m128(_mm256_cvtpd_ps(p.hi), _mm256_cvtpd_ps(p.lo)));
  }
  static Float8 pow(Float8 x, float n) {
    alignas(32) float a[8];
    x.store(a);
    for (float& e : a) e = powForLane(e, n);
    return Float8::load(a);
  }
};

}  // namespace phongdiff::scene
