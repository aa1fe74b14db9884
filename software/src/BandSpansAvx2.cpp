#include "BandSpansAvx2.hpp"

#include <immintrin.h>

#include <limits>

#include "FillConvention.hpp"

namespace phongdiff::software {

// This file is compiled with -mavx2: no inline template of a header is instantiated here
// (the linker could keep this copy for baseline code), and no vector constant lives at
// namespace scope (its initialiser would run AVX2 code at start-up on any CPU).
static_assert(sizeof(glm::uvec3) == 3 * sizeof(std::uint32_t));

std::size_t bandSpansAvx2(const BandSpanInput& in, std::uint32_t* span, std::uint32_t* needScalar) {
  // pixelRows: first = max((minY + adj) >> 8, 0), last = min((maxY - 1 + adj) >> 8, h - 1).
  constexpr int kAdj = kBottomEdgeRule ? 1 : 0;
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256i zero = _mm256_setzero_si256();
  const __m256i adjFirst = _mm256_set1_epi32(kAdj), adjLast = _mm256_set1_epi32(kAdj - 1);
  const __m256i lastRow = _mm256_set1_epi32(in.height - 1);
  const __m256i none = _mm256_set1_epi32(1);
  const __m128i bandShift = _mm_cvtsi32_si128(in.bandShift);
  std::size_t scalar = 0;
  // Vertex k of triangle i is word 3 i + k of the index list: three loads of its 24 words,
  // two blends and one permute per k; each vertex's fixedY by a scalar load.
  const __m256i pick[3] = {_mm256_setr_epi32(0, 3, 6, 1, 4, 7, 2, 5),
                           _mm256_setr_epi32(1, 4, 7, 2, 5, 0, 3, 6),
                           _mm256_setr_epi32(2, 5, 0, 3, 6, 1, 4, 7)};
  const __m256i outside = _mm256_set1_epi32(kOutsideFixedY);
  for (std::size_t b = 0; b < in.n; b += 8) {
    const std::size_t count = in.n - b < 8 ? in.n - b : 8;
    const __m256i live = _mm256_cmpgt_epi32(_mm256_set1_epi32(static_cast<int>(count)), lane);
    const int* tri = reinterpret_cast<const int*>(in.triangles + b);
    __m256i word[3];
    for (int w = 0; w < 3; ++w) {
      // Past the end, masked loads read nothing and give index 0 (a valid vertex).
      const __m256i within =
          _mm256_cmpgt_epi32(_mm256_set1_epi32(static_cast<int>(3 * count) - 8 * w), lane);
      word[w] = _mm256_maskload_epi32(tri + 8 * w, within);
    }
    // Word 3 i + k of lane i lies at position (3 i + k) mod 8 of load (3 i + k) / 8: for
    // k = 0 loads 1 and 2 give positions {1, 4, 7} and {2, 5}, for k = 1 {2, 5} and
    // {0, 3, 6}, for k = 2 {0, 3, 6} and {1, 4, 7}.
    const __m256i v0 = _mm256_permutevar8x32_epi32(
        _mm256_blend_epi32(_mm256_blend_epi32(word[0], word[1], 0x92), word[2], 0x24), pick[0]);
    const __m256i v1 = _mm256_permutevar8x32_epi32(
        _mm256_blend_epi32(_mm256_blend_epi32(word[0], word[1], 0x24), word[2], 0x49), pick[1]);
    const __m256i v2 = _mm256_permutevar8x32_epi32(
        _mm256_blend_epi32(_mm256_blend_epi32(word[0], word[1], 0x49), word[2], 0x92), pick[2]);
    // Scalar loads rather than gathers: eight loads and inserts cost less than a gather here.
    alignas(32) std::uint32_t idx[3][8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(idx[0]), v0);
    _mm256_store_si256(reinterpret_cast<__m256i*>(idx[1]), v1);
    _mm256_store_si256(reinterpret_cast<__m256i*>(idx[2]), v2);
    const std::int32_t* fy = in.fixedY;
    auto rowOf = [&](const std::uint32_t* i) {
      return _mm256_setr_epi32(fy[i[0]], fy[i[1]], fy[i[2]], fy[i[3]], fy[i[4]], fy[i[5]], fy[i[6]],
                               fy[i[7]]);
    };
    const __m256i y0 = rowOf(idx[0]), y1 = rowOf(idx[1]), y2 = rowOf(idx[2]);
    const __m256i minY = _mm256_min_epi32(_mm256_min_epi32(y0, y1), y2);
    const __m256i maxY = _mm256_max_epi32(_mm256_max_epi32(y0, y1), y2);
    const __m256i first =
        _mm256_max_epi32(_mm256_srai_epi32(_mm256_add_epi32(minY, adjFirst), kFixedOrder), zero);
    const __m256i last =
        _mm256_min_epi32(_mm256_srai_epi32(_mm256_add_epi32(maxY, adjLast), kFixedOrder), lastRow);
    // Some vertex outside the frustum or not finite: the caller's (scalar) path.
    const __m256i clipped = _mm256_cmpeq_epi32(minY, outside);
    const __m256i drawn =
        _mm256_andnot_si256(_mm256_or_si256(clipped, _mm256_cmpgt_epi32(first, last)), live);
    const __m256i firstBand = _mm256_sra_epi32(first, bandShift);
    const __m256i lastBand = _mm256_sra_epi32(last, bandShift);
    const __m256i packed = _mm256_or_si256(firstBand, _mm256_slli_epi32(lastBand, 16));
    const __m256i out = _mm256_blendv_epi8(none, packed, drawn);
    _mm256_maskstore_epi32(reinterpret_cast<int*>(span + b), live, out);
    for (unsigned m = static_cast<unsigned>(
             _mm256_movemask_ps(_mm256_castsi256_ps(_mm256_and_si256(clipped, live))));
         m != 0; m &= m - 1)
      needScalar[scalar++] =
          static_cast<std::uint32_t>(b) + static_cast<std::uint32_t>(__builtin_ctz(m));
  }
  return scalar;
}

void blockBandsAvx2(const std::uint32_t* span, std::size_t count, int* range) {
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256i low = _mm256_set1_epi32(0xFFFF), last15 = _mm256_set1_epi32(0x7FFF);
  const __m256i none = _mm256_set1_epi32(std::numeric_limits<std::int32_t>::max());
  const __m256i minusOne = _mm256_set1_epi32(-1);
  for (std::size_t block = 0; block < count; block += 64) {
    __m256i lo = none, hi = minusOne;
    const std::size_t end = count - block < 64 ? count : block + 64;
    for (std::size_t k = block; k < end; k += 8) {
      const __m256i live = _mm256_cmpgt_epi32(_mm256_set1_epi32(static_cast<int>(end - k)), lane);
      const __m256i s = _mm256_maskload_epi32(reinterpret_cast<const int*>(span + k), live);
      const __m256i first = _mm256_and_si256(s, low);
      const __m256i lastBand = _mm256_and_si256(_mm256_srli_epi32(s, 16), last15);
      const __m256i drawn = _mm256_andnot_si256(_mm256_cmpgt_epi32(first, lastBand), live);
      lo = _mm256_min_epi32(lo, _mm256_blendv_epi8(none, first, drawn));
      hi = _mm256_max_epi32(hi, _mm256_blendv_epi8(minusOne, lastBand, drawn));
    }
    alignas(32) int l[8], h[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(l), lo);
    _mm256_store_si256(reinterpret_cast<__m256i*>(h), hi);
    int a = l[0], z = h[0];
    for (int i = 1; i < 8; ++i) {
      a = l[i] < a ? l[i] : a;
      z = h[i] > z ? h[i] : z;
    }
    range[2 * (block / 64)] = a;
    range[2 * (block / 64) + 1] = z;
  }
}

std::uint64_t bandMaskAvx2(const std::uint32_t* span, std::size_t count, int band,
                           std::uint64_t* flagged) {
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256i b = _mm256_set1_epi32(band), low = _mm256_set1_epi32(0xFFFF);
  const __m256i last = _mm256_set1_epi32(0x7FFF);
  std::uint64_t mask = 0, flags = 0;
  for (std::size_t k = 0; k < count; k += 8) {
    const int left = static_cast<int>(count - k);
    const __m256i live = _mm256_cmpgt_epi32(_mm256_set1_epi32(left), lane);
    const __m256i s = _mm256_maskload_epi32(reinterpret_cast<const int*>(span + k), live);
    const __m256i outside =
        _mm256_or_si256(_mm256_cmpgt_epi32(_mm256_and_si256(s, low), b),
                        _mm256_cmpgt_epi32(b, _mm256_and_si256(_mm256_srli_epi32(s, 16), last)));
    const __m256i in = _mm256_andnot_si256(outside, live);
    mask |= static_cast<std::uint64_t>(_mm256_movemask_ps(_mm256_castsi256_ps(in))) << k;
    flags |=
        static_cast<std::uint64_t>(_mm256_movemask_ps(_mm256_castsi256_ps(_mm256_and_si256(in, s))))
        << k;
  }
  *flagged = flags;
  return mask;
}

}  // namespace phongdiff::software
