#pragma once
// Transposes between memory rows and AVX2 lanes, in loads, stores and shuffles (no gathers
// or scalar stores): eight vec3 to and from lanes of x, y and z, and an 8 x 8 block of
// floats. For files compiled with -mavx2 only; the unnamed namespace gives each its own
// copy, so that no baseline code can end up calling it.
#include <immintrin.h>

namespace phongdiff::software {
namespace {

// Three loads of two halves, then in each half the transpose of four vertices.
inline void loadVec3x8(const float* f, __m256& x, __m256& y, __m256& z) {
  // Half h holds vertices 4h .. 4h + 3: floats 12h .. 12h + 11.
  const __m256 m03 = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(f)),
                                          _mm_loadu_ps(f + 12), 1);  // x0 y0 z0 x1
  const __m256 m14 = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(f + 4)),
                                          _mm_loadu_ps(f + 16), 1);  // y1 z1 x2 y2
  const __m256 m25 = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(f + 8)),
                                          _mm_loadu_ps(f + 20), 1);        // z2 x3 y3 z3
  const __m256 xy = _mm256_shuffle_ps(m14, m25, _MM_SHUFFLE(2, 1, 3, 2));  // x2 y2 x3 y3
  const __m256 yz = _mm256_shuffle_ps(m03, m14, _MM_SHUFFLE(1, 0, 2, 1));  // y0 z0 y1 z1
  x = _mm256_shuffle_ps(m03, xy, _MM_SHUFFLE(2, 0, 3, 0));
  y = _mm256_shuffle_ps(yz, xy, _MM_SHUFFLE(3, 1, 2, 0));
  z = _mm256_shuffle_ps(yz, m25, _MM_SHUFFLE(3, 0, 3, 1));
}

// The inverse of loadVec3x8: 24 floats to f, in three stores of two halves.
inline void storeVec3x8(float* f, __m256 x, __m256 y, __m256 z) {
  // In each half, vertices v0..v3 as x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3.
  const __m256 xy02 = _mm256_shuffle_ps(x, y, _MM_SHUFFLE(2, 0, 2, 0));     // x0 x2 y0 y2
  const __m256 yz13 = _mm256_shuffle_ps(y, z, _MM_SHUFFLE(3, 1, 3, 1));     // y1 y3 z1 z3
  const __m256 zx = _mm256_shuffle_ps(z, x, _MM_SHUFFLE(3, 1, 2, 0));       // z0 z2 x1 x3
  const __m256 a = _mm256_shuffle_ps(xy02, zx, _MM_SHUFFLE(2, 0, 2, 0));    // x0 y0 z0 x1
  const __m256 b = _mm256_shuffle_ps(yz13, xy02, _MM_SHUFFLE(3, 1, 2, 0));  // y1 z1 x2 y2
  const __m256 c = _mm256_shuffle_ps(zx, yz13, _MM_SHUFFLE(3, 1, 3, 1));    // z2 x3 y3 z3
  _mm_storeu_ps(f, _mm256_castps256_ps128(a));
  _mm_storeu_ps(f + 4, _mm256_castps256_ps128(b));
  _mm_storeu_ps(f + 8, _mm256_castps256_ps128(c));
  _mm_storeu_ps(f + 12, _mm256_extractf128_ps(a, 1));
  _mm_storeu_ps(f + 16, _mm256_extractf128_ps(b, 1));
  _mm_storeu_ps(f + 20, _mm256_extractf128_ps(c, 1));
}

// Rows r[0..7] into columns: c[j] holds r[i][j] in lane i (an 8 x 8 transpose).
inline void transpose8x8(const __m256* r, __m256 (&c)[8]) {
  const __m256 t0 = _mm256_unpacklo_ps(r[0], r[1]), t1 = _mm256_unpackhi_ps(r[0], r[1]);
  const __m256 t2 = _mm256_unpacklo_ps(r[2], r[3]), t3 = _mm256_unpackhi_ps(r[2], r[3]);
  const __m256 t4 = _mm256_unpacklo_ps(r[4], r[5]), t5 = _mm256_unpackhi_ps(r[4], r[5]);
  const __m256 t6 = _mm256_unpacklo_ps(r[6], r[7]), t7 = _mm256_unpackhi_ps(r[6], r[7]);
  // Columns j (low half) and j + 4 (high half), of rows 0..3 and 4..7.
  const __m256 q0 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0));
  const __m256 q1 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2));
  const __m256 q2 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0));
  const __m256 q3 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2));
  const __m256 q4 = _mm256_shuffle_ps(t4, t6, _MM_SHUFFLE(1, 0, 1, 0));
  const __m256 q5 = _mm256_shuffle_ps(t4, t6, _MM_SHUFFLE(3, 2, 3, 2));
  const __m256 q6 = _mm256_shuffle_ps(t5, t7, _MM_SHUFFLE(1, 0, 1, 0));
  const __m256 q7 = _mm256_shuffle_ps(t5, t7, _MM_SHUFFLE(3, 2, 3, 2));
  c[0] = _mm256_permute2f128_ps(q0, q4, 0x20);
  c[1] = _mm256_permute2f128_ps(q1, q5, 0x20);
  c[2] = _mm256_permute2f128_ps(q2, q6, 0x20);
  c[3] = _mm256_permute2f128_ps(q3, q7, 0x20);
  c[4] = _mm256_permute2f128_ps(q0, q4, 0x31);
  c[5] = _mm256_permute2f128_ps(q1, q5, 0x31);
  c[6] = _mm256_permute2f128_ps(q2, q6, 0x31);
  c[7] = _mm256_permute2f128_ps(q3, q7, 0x31);
}

}  // namespace
}  // namespace phongdiff::software
