#pragma once
// Eight float lanes in one AVX2 register for the ꟻLIP kernels (FlipKernelImpl.hpp). Every
// operation is the scalar lane's IEEE operation but pow, which is exp2 of y log2 x by short
// polynomials (FMA inside; about 2e-7 relative error) where the scalar lane calls powf
// (tests/compare/FlipKernelTest.cpp bounds the difference). Only for code compiled with -mavx2
// -mfma and called after a runtime check of the CPU (FlipKernels.cpp). In an unnamed namespace, so
// that what a translation unit instantiates with it stays in that unit.
#if !defined(__AVX2__) || !defined(__FMA__)
#error "FlipAvx2Lane.hpp needs -mavx2 -mfma"
#endif
#include <immintrin.h>

namespace phongdiff::compare {

namespace {

// One value per lane; a float stands for the same value in every lane.
struct Float8Value {
  __m256 v;
  Float8Value() = default;
  Float8Value(float x) : v(_mm256_set1_ps(x)) {}  // NOLINT: a uniform value in every lane
  explicit Float8Value(__m256 x) : v(x) {}
};
inline Float8Value operator+(Float8Value a, Float8Value b) {
  return Float8Value(_mm256_add_ps(a.v, b.v));
}
inline Float8Value operator-(Float8Value a, Float8Value b) {
  return Float8Value(_mm256_sub_ps(a.v, b.v));
}
inline Float8Value operator*(Float8Value a, Float8Value b) {
  return Float8Value(_mm256_mul_ps(a.v, b.v));
}
inline Float8Value operator/(Float8Value a, Float8Value b) {
  return Float8Value(_mm256_div_ps(a.v, b.v));
}

struct Float8Mask {
  __m256 m;  // all bits set where the condition holds
};

struct Avx2Lane {
  using Value = Float8Value;
  using Mask = Float8Mask;
  static constexpr int kWidth = 8;
  static Float8Value load(const float* p) { return Float8Value(_mm256_loadu_ps(p)); }
  static void store(float* p, Float8Value x) { _mm256_storeu_ps(p, x.v); }
  // a * b + c with two roundings, as the scalar lane (and the reference's a += w * x): the
  // filtered values are the scalar kernel's bits, so two images equal in a neighbourhood
  // filter to equal values. (A fused multiply-add would not be faster here: a Zen 4 core
  // issues two multiplies and two adds a cycle.)
  static Float8Value mulAdd(Float8Value a, Float8Value b, Float8Value c) {
    return Float8Value(_mm256_add_ps(_mm256_mul_ps(a.v, b.v), c.v));
  }
  // maxps(x, y) is x > y ? x : y, minps(y, x) is y < x ? y : x: the scalar lane's rules, NaN
  // included.
  static Float8Value max(Float8Value x, Float8Value y) {
    return Float8Value(_mm256_max_ps(x.v, y.v));
  }
  static Float8Value min(Float8Value x, Float8Value y) {
    return Float8Value(_mm256_min_ps(y.v, x.v));
  }
  static Float8Value abs(Float8Value x) {
    return Float8Value(_mm256_andnot_ps(_mm256_set1_ps(-0.0f), x.v));
  }
  static Float8Value sqrt(Float8Value x) { return Float8Value(_mm256_sqrt_ps(x.v)); }
  static Float8Mask less(Float8Value x, Float8Value y) {
    return {_mm256_cmp_ps(x.v, y.v, _CMP_LT_OQ)};
  }
  static Float8Mask greater(Float8Value x, Float8Value y) {
    return {_mm256_cmp_ps(x.v, y.v, _CMP_GT_OQ)};
  }
  static Float8Value select(Float8Mask m, Float8Value a, Float8Value b) {
    return Float8Value(_mm256_blendv_ps(b.v, a.v, m.m));
  }
  static Float8Value pow(Float8Value x, Float8Value y) { return Float8Value(powPs(x.v, y.v)); }

  // log2 of a positive normal x: x = m 2^e with m in [sqrt(1/2), sqrt(2)), ln m by the series
  // of 2 atanh((m - 1) / (m + 1)) to the ninth power (|t| <= 0.1716: error below 2e-9).
  static __m256 log2Ps(__m256 x) {
    const __m256i bits = _mm256_castps_si256(x);
    __m256i e = _mm256_sub_epi32(_mm256_srli_epi32(bits, 23), _mm256_set1_epi32(127));
    __m256 m = _mm256_castsi256_ps(_mm256_or_si256(
        _mm256_and_si256(bits, _mm256_set1_epi32(0x007fffff)), _mm256_set1_epi32(0x3f800000)));
    const __m256 big = _mm256_cmp_ps(m, _mm256_set1_ps(1.41421356f), _CMP_GE_OQ);
    m = _mm256_blendv_ps(m, _mm256_mul_ps(m, _mm256_set1_ps(0.5f)), big);
    e = _mm256_sub_epi32(e, _mm256_castps_si256(big));  // big lanes are -1: e + 1
    const __m256 one = _mm256_set1_ps(1.0f);
    const __m256 t = _mm256_div_ps(_mm256_sub_ps(m, one), _mm256_add_ps(m, one));
    const __m256 t2 = _mm256_mul_ps(t, t);
    __m256 s = _mm256_set1_ps(1.0f / 9.0f);
    s = _mm256_fmadd_ps(s, t2, _mm256_set1_ps(1.0f / 7.0f));
    s = _mm256_fmadd_ps(s, t2, _mm256_set1_ps(1.0f / 5.0f));
    s = _mm256_fmadd_ps(s, t2, _mm256_set1_ps(1.0f / 3.0f));
    s = _mm256_fmadd_ps(s, t2, one);
    const __m256 lnM = _mm256_mul_ps(_mm256_mul_ps(_mm256_set1_ps(2.0f), t), s);
    return _mm256_fmadd_ps(lnM, _mm256_set1_ps(1.44269504f), _mm256_cvtepi32_ps(e));
  }

  // 2^v for v <= 128: v = n + f with f in [-1/2, 1/2], 2^f by its Taylor series to the seventh
  // power (error below 1e-8), n added to the exponent; 0 below 2^-126.
  static __m256 exp2Ps(__m256 v) {
    const __m256 clamped = _mm256_max_ps(v, _mm256_set1_ps(-126.0f));
    const __m256 n = _mm256_round_ps(clamped, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
    const __m256 f = _mm256_mul_ps(_mm256_sub_ps(clamped, n), _mm256_set1_ps(0.693147181f));
    __m256 p = _mm256_set1_ps(1.0f / 5040.0f);
    p = _mm256_fmadd_ps(p, f, _mm256_set1_ps(1.0f / 720.0f));
    p = _mm256_fmadd_ps(p, f, _mm256_set1_ps(1.0f / 120.0f));
    p = _mm256_fmadd_ps(p, f, _mm256_set1_ps(1.0f / 24.0f));
    p = _mm256_fmadd_ps(p, f, _mm256_set1_ps(1.0f / 6.0f));
    p = _mm256_fmadd_ps(p, f, _mm256_set1_ps(0.5f));
    p = _mm256_fmadd_ps(p, f, _mm256_set1_ps(1.0f));
    p = _mm256_fmadd_ps(p, f, _mm256_set1_ps(1.0f));
    const __m256i scale = _mm256_slli_epi32(_mm256_cvtps_epi32(n), 23);
    const __m256 r = _mm256_castsi256_ps(_mm256_add_epi32(_mm256_castps_si256(p), scale));
    return _mm256_and_ps(r, _mm256_cmp_ps(v, _mm256_set1_ps(-126.0f), _CMP_GE_OQ));
  }

  // x^y for x >= 0 and y >= 0 with y log2 x <= 128: 0^y is 0 for y > 0 and x^0 is 1 (powf's
  // rules); x below the smallest normal float counts as 0.
  static __m256 powPs(__m256 x, __m256 y) {
    const __m256 tiny = _mm256_cmp_ps(x, _mm256_set1_ps(1.17549435e-38f), _CMP_LT_OQ);
    const __m256 safe = _mm256_blendv_ps(x, _mm256_set1_ps(1.0f), tiny);
    __m256 r = exp2Ps(_mm256_mul_ps(y, log2Ps(safe)));
    r = _mm256_andnot_ps(tiny, r);
    return _mm256_blendv_ps(r, _mm256_set1_ps(1.0f),
                            _mm256_cmp_ps(y, _mm256_setzero_ps(), _CMP_EQ_OQ));
  }
};

}  // namespace

}  // namespace phongdiff::compare
