#include "VertexTransform.hpp"

#include <immintrin.h>

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "FillConvention.hpp"
#include "LaneTranspose.hpp"

namespace phongdiff::software {

namespace {

// This file is compiled with -mavx2. Inline functions of headers (windowVertex, glm's
// operators, std::min, ...) instantiated here could be the copy the linker keeps for baseline
// code, so the matrix and the vertices are read as floats and nothing of glm is called.
static_assert(sizeof(glm::vec3) == 3 * sizeof(float));
static_assert(sizeof(glm::mat4) == 16 * sizeof(float));
static_assert(sizeof(ScreenVertex<float>) == 4 * sizeof(float) &&
              offsetof(ScreenVertex<float>, iw) == 3 * sizeof(float));

// The matrix's sixteen floats broadcast, column j's row r at [4 * j + r], and the viewport's
// constants. Built per call (no vector constant at namespace scope: its initialiser would
// run AVX2 code at start-up on any CPU).
struct Constants {
  __m256 m[16];
  __m256 hw, hh, sy, half, fixedOne, notFinite, absMask, infinity;
};

// Row r of the clip position: ((m[0][r] x + m[1][r] y) + m[2][r] z) + m[3][r], as transform.
inline __m256 clipRow(const Constants& k, int r, __m256 x, __m256 y, __m256 z) {
  const __m256 xy = _mm256_add_ps(_mm256_mul_ps(k.m[r], x), _mm256_mul_ps(k.m[4 + r], y));
  return _mm256_add_ps(_mm256_add_ps(xy, _mm256_mul_ps(k.m[8 + r], z)), k.m[12 + r]);
}

// Clipper.cpp's outcode: bit k where !(planeDistance(clip, k) >= 0), NaN counting as outside
// (the unordered not-greater-or-equal compare).
inline __m256i outcode8(__m256 x, __m256 y, __m256 z, __m256 w) {
  const __m256 zero = _mm256_setzero_ps();
  const __m256 d[6] = {_mm256_sub_ps(w, x), _mm256_add_ps(x, w), _mm256_sub_ps(w, y),
                       _mm256_add_ps(y, w), _mm256_add_ps(z, w), _mm256_sub_ps(w, z)};
  __m256i code = _mm256_setzero_si256();
  for (int p = 0; p < 6; ++p) {
    const __m256i outside = _mm256_castps_si256(_mm256_cmp_ps(d[p], zero, _CMP_NGE_UQ));
    code = _mm256_or_si256(code, _mm256_and_si256(outside, _mm256_set1_epi32(1 << p)));
  }
  return code;
}

// All-ones where |v| < inf: not NaN and not infinite, as std::isfinite.
inline __m256 finite8(const Constants& k, __m256 v) {
  return _mm256_cmp_ps(_mm256_and_ps(v, k.absMask), k.infinity, _CMP_LT_OQ);
}

// snapToFixed: static_cast<int32_t>(lrint(scaled)). lrint is the 64-bit conversion (cvtss2si
// to a 64-bit register: round under MXCSR, INT64_MIN for NaN and |scaled| >= 2^63), of which
// the cast keeps the low 32 bits. Below 2^31 in magnitude that is cvtps2dq's result. Above, the
// float is an integer m 2^e (m its 24-bit significand, e >= 8): the low 32 bits are m << e
// (0 once e >= 32, which also covers 2^63 and more, infinity and NaN), negated when negative.
inline __m256i snap8(const Constants& k, __m256 window) {
  const __m256 scaled = _mm256_mul_ps(_mm256_sub_ps(window, k.half), k.fixedOne);
  const __m256i small = _mm256_cvtps_epi32(scaled);
  const __m256i bits = _mm256_castps_si256(scaled);
  const __m256i exponent = _mm256_and_si256(_mm256_srli_epi32(bits, 23), _mm256_set1_epi32(0xff));
  const __m256i significand = _mm256_or_si256(_mm256_and_si256(bits, _mm256_set1_epi32(0x7fffff)),
                                              _mm256_set1_epi32(0x800000));
  // exponent - 150 >= 8 here; _mm256_sllv_epi32 gives 0 for shifts of 32 or more.
  const __m256i magnitude =
      _mm256_sllv_epi32(significand, _mm256_sub_epi32(exponent, _mm256_set1_epi32(150)));
  const __m256i negative = _mm256_srai_epi32(bits, 31);
  const __m256i large =
      _mm256_sub_epi32(_mm256_xor_si256(magnitude, negative), negative);  // -m where negative
  const __m256i isSmall = _mm256_cmpgt_epi32(_mm256_set1_epi32(127 + 31), exponent);
  return _mm256_blendv_epi8(large, small, isSmall);
}

// Eight vertices from f (24 floats) to screen (32 floats), code and fixedY (eight each).
inline void transform8(const Constants& k, const float* f, float* screen, std::uint32_t* code,
                       std::int32_t* fixedY) {
  __m256 px, py, pz;
  loadVec3x8(f, px, py, pz);
  const __m256 x = clipRow(k, 0, px, py, pz), y = clipRow(k, 1, px, py, pz),
               z = clipRow(k, 2, px, py, pz), w = clipRow(k, 3, px, py, pz);
  // windowVertex(VertexStage): a division, then fma(c iw, s, t).
  const __m256 iw = _mm256_div_ps(_mm256_set1_ps(1.0f), w);
  const __m256 wx = _mm256_fmadd_ps(_mm256_mul_ps(x, iw), k.hw, k.hw);
  const __m256 wy = _mm256_fmadd_ps(_mm256_mul_ps(y, iw), k.sy, k.hh);
  const __m256 wz = _mm256_fmadd_ps(_mm256_mul_ps(z, iw), k.half, k.half);

  const __m256 finite = _mm256_and_ps(_mm256_and_ps(finite8(k, x), finite8(k, y)),
                                      _mm256_and_ps(finite8(k, z), finite8(k, w)));
  const __m256i codes = _mm256_castps_si256(
      _mm256_blendv_ps(k.notFinite, _mm256_castsi256_ps(outcode8(x, y, z, w)), finite));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(code), codes);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(fixedY), snap8(k, wy));

  // Vertex i as (wx, wy, wz, iw): q[i] holds vertex i in its low half and i + 4 in its high.
  const __m256 t0 = _mm256_unpacklo_ps(wx, wy), t1 = _mm256_unpackhi_ps(wx, wy);
  const __m256 t2 = _mm256_unpacklo_ps(wz, iw), t3 = _mm256_unpackhi_ps(wz, iw);
  const __m256 q[4] = {_mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0)),
                       _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2)),
                       _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0)),
                       _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2))};
  if ((reinterpret_cast<std::uintptr_t>(screen) & 15u) == 0) {
    for (int i = 0; i < 4; ++i) {
      _mm_stream_ps(screen + 4 * i, _mm256_castps256_ps128(q[i]));
      _mm_stream_ps(screen + 16 + 4 * i, _mm256_extractf128_ps(q[i], 1));
    }
    return;
  }
  for (int i = 0; i < 4; ++i) {
    _mm_storeu_ps(screen + 4 * i, _mm256_castps256_ps128(q[i]));
    _mm_storeu_ps(screen + 16 + 4 * i, _mm256_extractf128_ps(q[i], 1));
  }
}

}  // namespace

void transformVerticesAvx2(const glm::mat4& mvp, const glm::vec3* positions, std::size_t count,
                           int width, int height, std::uint32_t notFiniteCode,
                           ScreenVertex<float>* screen, std::uint32_t* code, std::int32_t* fixedY) {
  float m[16];
  std::memcpy(m, &mvp, sizeof m);
  Constants k;
  for (int i = 0; i < 16; ++i) k.m[i] = _mm256_set1_ps(m[i]);
  const float hw = 0.5f * static_cast<float>(width), hh = 0.5f * static_cast<float>(height);
  k.hw = _mm256_set1_ps(hw);
  k.hh = _mm256_set1_ps(hh);
  k.sy = _mm256_set1_ps(kFramebufferYZeroTop ? -hh : hh);
  k.half = _mm256_set1_ps(0.5f);
  k.fixedOne = _mm256_set1_ps(static_cast<float>(kFixedOne));
  k.notFinite = _mm256_castsi256_ps(_mm256_set1_epi32(static_cast<int>(notFiniteCode)));
  k.absMask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
  k.infinity = _mm256_castsi256_ps(_mm256_set1_epi32(0x7f800000));

  const float* in = reinterpret_cast<const float*>(positions);
  float* out = reinterpret_cast<float*>(screen);
  std::size_t v = 0;
  for (; v + 8 <= count; v += 8) transform8(k, in + 3 * v, out + 4 * v, code + v, fixedY + v);
  if (v == count) return _mm_sfence();
  // The last 1-7 vertices through the same lanes, padded with zeros whose results are dropped.
  const std::size_t n = count - v;
  float padded[24] = {};
  float screenTail[32];
  std::uint32_t codeTail[8];
  std::int32_t fixedYTail[8];
  std::memcpy(padded, in + 3 * v, n * 3 * sizeof(float));
  transform8(k, padded, screenTail, codeTail, fixedYTail);
  std::memcpy(out + 4 * v, screenTail, n * 4 * sizeof(float));
  std::memcpy(code + v, codeTail, n * sizeof(std::uint32_t));
  std::memcpy(fixedY + v, fixedYTail, n * sizeof(std::int32_t));
  _mm_sfence();
}

}  // namespace phongdiff::software
