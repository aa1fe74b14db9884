#include "BandSpansAvx2.hpp"

#include <immintrin.h>

#include <limits>

#include "phongdiff/software/FillConvention.hpp"

namespace phongdiff::software {

// This file is compiled with -mavx2: no inline template of a header is instantiated here
// (the linker could keep this copy for baseline code), and no vector constant lives at
// namespace scope (its initialiser would run AVX2 code at start-up on any CPU).
static_assert(sizeof(glm::uvec3) == 3 * sizeof(std::uint32_t));

std::size_t bandSpansAvx2(const BandSpanInput& in, std::uint32_t* span, std::uint32_t* needScalar,
                          int* lo, int* hi) {
  // pixelRows: first = max((minY + adj) >> 8, 0), last = min((maxY - 1 + adj) >> 8, h - 1).
  constexpr int adj = kBottomEdgeRule ? 1 : 0;
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256i stride3 = _mm256_mullo_epi32(lane, _mm256_set1_epi32(3));
  const __m256i zero = _mm256_setzero_si256();
  const __m256i adjFirst = _mm256_set1_epi32(adj), adjLast = _mm256_set1_epi32(adj - 1);
  const __m256i lastRow = _mm256_set1_epi32(in.height - 1);
  const __m256i none = _mm256_set1_epi32(1);
  const __m128i bandShift = _mm_cvtsi32_si128(in.bandShift);
  __m256i loBand = _mm256_set1_epi32(std::numeric_limits<std::int32_t>::max());
  __m256i hiBand = _mm256_set1_epi32(-1);
  std::size_t scalar = 0;
  const int* code = reinterpret_cast<const int*>(in.code);
  for (std::size_t b = 0; b < in.n; b += 8) {
    const std::size_t count = in.n - b < 8 ? in.n - b : 8;
    const __m256i live = _mm256_cmpgt_epi32(_mm256_set1_epi32(static_cast<int>(count)), lane);
    const int* tri = reinterpret_cast<const int*>(in.triangles + b);
    // Lanes past the end read vertex 0 (the first triangle's first index is valid).
    __m256i v[3], c = zero, minY, maxY;
    for (int k = 0; k < 3; ++k) v[k] = _mm256_mask_i32gather_epi32(zero, tri + k, stride3, live, 4);
    for (int k = 0; k < 3; ++k) c = _mm256_or_si256(c, _mm256_i32gather_epi32(code, v[k], 4));
    {
      const __m256i y0 = _mm256_i32gather_epi32(in.fixedY, v[0], 4);
      const __m256i y1 = _mm256_i32gather_epi32(in.fixedY, v[1], 4);
      const __m256i y2 = _mm256_i32gather_epi32(in.fixedY, v[2], 4);
      minY = _mm256_min_epi32(_mm256_min_epi32(y0, y1), y2);
      maxY = _mm256_max_epi32(_mm256_max_epi32(y0, y1), y2);
    }
    const __m256i first =
        _mm256_max_epi32(_mm256_srai_epi32(_mm256_add_epi32(minY, adjFirst), kFixedOrder), zero);
    const __m256i last =
        _mm256_min_epi32(_mm256_srai_epi32(_mm256_add_epi32(maxY, adjLast), kFixedOrder), lastRow);
    // Some vertex outside a frustum plane or not finite: the caller's (scalar) path.
    const __m256i clippedAny = _mm256_xor_si256(_mm256_cmpeq_epi32(c, zero), _mm256_set1_epi32(-1));
    const __m256i drawn =
        _mm256_andnot_si256(_mm256_or_si256(clippedAny, _mm256_cmpgt_epi32(first, last)), live);
    const __m256i firstBand = _mm256_sra_epi32(first, bandShift);
    const __m256i lastBand = _mm256_sra_epi32(last, bandShift);
    const __m256i packed = _mm256_or_si256(firstBand, _mm256_slli_epi32(lastBand, 16));
    const __m256i out = _mm256_blendv_epi8(none, packed, drawn);
    _mm256_maskstore_epi32(reinterpret_cast<int*>(span + b), live, out);
    loBand = _mm256_min_epi32(loBand, _mm256_blendv_epi8(loBand, firstBand, drawn));
    hiBand = _mm256_max_epi32(hiBand, _mm256_blendv_epi8(hiBand, lastBand, drawn));
    for (unsigned m = static_cast<unsigned>(
             _mm256_movemask_ps(_mm256_castsi256_ps(_mm256_and_si256(clippedAny, live))));
         m != 0; m &= m - 1)
      needScalar[scalar++] =
          static_cast<std::uint32_t>(b) + static_cast<std::uint32_t>(__builtin_ctz(m));
  }
  alignas(32) int l[8], h[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(l), loBand);
  _mm256_store_si256(reinterpret_cast<__m256i*>(h), hiBand);
  int a = l[0], z = h[0];
  for (int i = 1; i < 8; ++i) {
    a = l[i] < a ? l[i] : a;
    z = h[i] > z ? h[i] : z;
  }
  *lo = a;
  *hi = z;
  return scalar;
}

std::uint64_t bandMaskAvx2(const std::uint32_t* span, std::size_t count, int band) {
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256i b = _mm256_set1_epi32(band), low = _mm256_set1_epi32(0xFFFF);
  const __m256i last = _mm256_set1_epi32(0x7FFF);
  std::uint64_t mask = 0;
  for (std::size_t k = 0; k < count; k += 8) {
    const int left = static_cast<int>(count - k);
    const __m256i live = _mm256_cmpgt_epi32(_mm256_set1_epi32(left), lane);
    const __m256i s = _mm256_maskload_epi32(reinterpret_cast<const int*>(span + k), live);
    const __m256i outside =
        _mm256_or_si256(_mm256_cmpgt_epi32(_mm256_and_si256(s, low), b),
                        _mm256_cmpgt_epi32(b, _mm256_and_si256(_mm256_srli_epi32(s, 16), last)));
    const __m256i in = _mm256_andnot_si256(outside, live);
    mask |= static_cast<std::uint64_t>(_mm256_movemask_ps(_mm256_castsi256_ps(in))) << k;
  }
  return mask;
}

}  // namespace phongdiff::software
