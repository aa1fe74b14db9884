#include "PngUnfilter.hpp"

#include <emmintrin.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace phongdiff::compare {

namespace {

enum Filter { kNone = 0, kSub = 1, kUp = 2, kAverage = 3, kPaeth = 4 };

// Bytes i >= bpp add the byte bpp to their left (the first pixel has none).
template <int Bpp>
void subScalar(std::uint8_t* row, std::size_t from, std::size_t n) {
  for (std::size_t i = std::max<std::size_t>(from, Bpp); i < n; ++i)
    row[i] = static_cast<std::uint8_t>(row[i] + row[i - Bpp]);
}

// Sub over 4 pixels per step: a prefix sum of the step's pixels (two shifted adds) plus the
// last pixel of the step before, broadcast. 4-byte pixels: 16 bytes a step.
void sub4(std::uint8_t* row, std::size_t n) {
  __m128i carry = _mm_setzero_si128();
  std::size_t i = 0;
  for (; i + 16 <= n; i += 16) {
    __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + i));
    v = _mm_add_epi8(v, _mm_slli_si128(v, 4));
    v = _mm_add_epi8(v, _mm_slli_si128(v, 8));
    v = _mm_add_epi8(v, carry);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(row + i), v);
    carry = _mm_shuffle_epi32(v, 0xff);
  }
  subScalar<4>(row, i, n);
}

// 3-byte pixels: 12 bytes a step (the 16-byte load reads 4 bytes ahead, never stored).
void sub3(std::uint8_t* row, std::size_t n) {
  const __m128i low12 = _mm_setr_epi32(-1, -1, -1, 0);
  const __m128i low3 = _mm_setr_epi32(0x00ffffff, 0, 0, 0);
  __m128i carry = _mm_setzero_si128();
  std::size_t i = 0;
  for (; i + 16 <= n; i += 12) {
    __m128i v = _mm_and_si128(_mm_loadu_si128(reinterpret_cast<const __m128i*>(row + i)), low12);
    v = _mm_add_epi8(v, _mm_slli_si128(v, 3));
    v = _mm_add_epi8(v, _mm_slli_si128(v, 6));
    v = _mm_add_epi8(v, carry);
    _mm_storel_epi64(reinterpret_cast<__m128i*>(row + i), v);
    const int high = _mm_cvtsi128_si32(_mm_srli_si128(v, 8));
    std::memcpy(row + i + 8, &high, 4);
    // The step's last pixel (bytes 9..11) in bytes 0..2, then copied to the other three.
    __m128i last = _mm_and_si128(_mm_srli_si128(v, 9), low3);
    last = _mm_or_si128(last, _mm_slli_si128(last, 3));
    carry = _mm_and_si128(_mm_or_si128(last, _mm_slli_si128(last, 6)), low12);
  }
  subScalar<3>(row, i, n);
}

void sub(int bpp, std::uint8_t* row, std::size_t n) {
  switch (bpp) {
    case 1:
      subScalar<1>(row, 0, n);
      break;
    case 2:
      subScalar<2>(row, 0, n);
      break;
    case 3:
      sub3(row, n);
      break;
    default:
      sub4(row, n);
      break;
  }
}

void up(std::uint8_t* row, const std::uint8_t* prior, std::size_t n) {
  std::size_t i = 0;
  for (; i + 16 <= n; i += 16) {
    const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + i));
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(prior + i));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(row + i), _mm_add_epi8(a, b));
  }
  for (; i < n; ++i) row[i] = static_cast<std::uint8_t>(row[i] + prior[i]);
}

// Average and Paeth depend on the byte to the left as soon as it is known: byte by byte,
// with the pixel size a constant so the loop over a pixel's bytes unrolls.
template <int Bpp>
void average(std::uint8_t* row, const std::uint8_t* prior, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const int left = i >= Bpp ? row[i - Bpp] : 0;
    row[i] = static_cast<std::uint8_t>(row[i] + ((left + prior[i]) >> 1));
  }
}

template <int Bpp>
void paeth(std::uint8_t* row, const std::uint8_t* prior, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const int a = i >= Bpp ? row[i - Bpp] : 0;
    const int b = prior[i];
    const int c = i >= Bpp ? prior[i - Bpp] : 0;
    const int pa = std::abs(b - c);
    const int pb = std::abs(a - c);
    const int pc = std::abs(a + b - 2 * c);
    const int predicted = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
    row[i] = static_cast<std::uint8_t>(row[i] + predicted);
  }
}

template <int Bpp>
void predictive(int filter, std::uint8_t* row, const std::uint8_t* prior, std::size_t n) {
  if (filter == kAverage)
    average<Bpp>(row, prior, n);
  else
    paeth<Bpp>(row, prior, n);
}

}  // namespace

bool unfilterPngRow(int filter, int bytesPerPixel, std::uint8_t* row, const std::uint8_t* prior,
                    std::size_t n) {
  switch (filter) {
    case kNone:
      return true;
    case kSub:
      sub(bytesPerPixel, row, n);
      return true;
    case kUp:
      up(row, prior, n);
      return true;
    case kAverage:
    case kPaeth:
      switch (bytesPerPixel) {
        case 1:
          predictive<1>(filter, row, prior, n);
          break;
        case 2:
          predictive<2>(filter, row, prior, n);
          break;
        case 3:
          predictive<3>(filter, row, prior, n);
          break;
        default:
          predictive<4>(filter, row, prior, n);
          break;
      }
      return true;
    default:
      return false;
  }
}

}  // namespace phongdiff::compare
