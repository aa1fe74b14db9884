#include "TriangleSetupAvx2.hpp"

#include <immintrin.h>

#include <cstdint>
#include <cstring>
#include <limits>

namespace phongdiff::software {

namespace {

// This file is compiled with -mavx2: no std::min, std::max or other inline template of a
// header that baseline code could end up calling through the copy made here. Vector
// constants are built inside the function (one at namespace scope would be initialised
// with AVX2 code at start-up on any CPU).

// The lanes compute exactly where every snapped coordinate s lies in [-2^30, 2^30 - 1]:
//  - a difference of two is within +-(2^31 - 1): the int32 dcdx, dcdy and area operands,
//    as in setupTriangle, without overflow;
//  - a product of such a difference and a coordinate is below 2^61 in magnitude, a product
//    of two differences below 2^62, so the int64 area (a difference of two products, < 2^63)
//    and each edge's c (< 2^62) are exact, and so are they in setupTriangle;
//  - maxXf - 1 and minYf + 1 stay in int32.
// cvtps2dq gives 0x80000000 for NaN, +-inf and any value beyond int32, which lies outside
// the range too; within int32 it rounds as lrint does (both under the current rounding
// mode, round-half-even by default), so a lane in range has setupTriangle's snapped values.
// s + 2^30 (wrapping) has its sign bit clear exactly for s in the range.
constexpr std::int32_t kRangeOffset = std::int32_t{1} << 30;

// int64 values of eight lanes: lanes 0, 2, 4, 6 in `even`, lanes 1, 3, 5, 7 in `odd`
// (the layout of _mm256_mul_epi32, which multiplies the low 32 bits of each 64-bit lane).
struct Wide {
  __m256i even, odd;
};

inline Wide mulWide(__m256i a, __m256i b) {
  return {_mm256_mul_epi32(a, b),
          _mm256_mul_epi32(_mm256_srli_epi64(a, 32), _mm256_srli_epi64(b, 32))};
}

inline Wide subWide(Wide a, Wide b) {
  return {_mm256_sub_epi64(a.even, b.even), _mm256_sub_epi64(a.odd, b.odd)};
}

// A per-64-bit-lane mask (all ones or zero) back to a per-32-bit-lane mask of the eight lanes.
inline __m256i narrowMask(__m256i even, __m256i odd) {
  return _mm256_blend_epi32(even, odd, 0xAA);
}

inline __m256i min3(__m256i a, __m256i b, __m256i c) {
  return _mm256_min_epi32(_mm256_min_epi32(a, b), c);
}
inline __m256i max3(__m256i a, __m256i b, __m256i c) {
  return _mm256_max_epi32(_mm256_max_epi32(a, b), c);
}

// -1 on lanes where v is NaN or +-inf.
inline __m256i nonFinite(__m256 v) {
  const __m256i exponent = _mm256_set1_epi32(0x7F800000);
  return _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_castps_si256(v), exponent), exponent);
}

inline __m256 blendFloat(__m256 a, __m256 b, __m256i mask) {
  return _mm256_blendv_ps(a, b, _mm256_castsi256_ps(mask));
}

// p[0] and p[1] exchanged on the lanes of `mask`.
inline void swapFirstTwo(__m256 (&p)[3], __m256i mask) {
  const __m256 p0 = p[0];
  p[0] = blendFloat(p[0], p[1], mask);
  p[1] = blendFloat(p[1], p0, mask);
}

inline unsigned laneBits(__m256i mask) {
  return static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(mask)));
}

// What the lanes hand to the per-lane stores.
struct Lanes {
  alignas(32) std::int64_t c[3][2][4];  // edge k, lane i: c[k][i & 1][i >> 1]
  alignas(32) std::int64_t area[2][4];
  alignas(32) std::int32_t dcdx[3][8], dcdy[3][8], bias[3][8];
  alignas(32) std::int32_t minX[8], maxX[8], minY[8], maxY[8], int32Edges[8];
  alignas(32) float z0[8], dzdx[8], dzdy[8];
};

inline void storeWide(std::int64_t (&dst)[2][4], Wide w) {
  _mm256_store_si256(reinterpret_cast<__m256i*>(dst[0]), w.even);
  _mm256_store_si256(reinterpret_cast<__m256i*>(dst[1]), w.odd);
}

inline void store(std::int32_t* dst, __m256i v) {
  _mm256_store_si256(reinterpret_cast<__m256i*>(dst), v);
}

}  // namespace

unsigned setupTriangles8Avx2(const WindowTriangles8& in, int count, int width, int height,
                             RasterTriangle* out, unsigned* swapped) {
  const unsigned live = count >= 8 ? 0xFFu : count <= 0 ? 0u : (1u << count) - 1u;
  const __m256i zero = _mm256_setzero_si256();

  // snapToFixed: (v - 0.5) * 256, each rounded in float, then cvtps2dq.
  __m256i x[3], y[3];
  __m256i rangeSigns = zero;
  {
    const __m256 half = _mm256_set1_ps(0.5f), scale = _mm256_set1_ps(float(kFixedOne));
    const __m256i offset = _mm256_set1_epi32(kRangeOffset);
    for (int k = 0; k < 3; ++k) {
      x[k] = _mm256_cvtps_epi32(_mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(in.x[k]), half), scale));
      y[k] = _mm256_cvtps_epi32(_mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(in.y[k]), half), scale));
      rangeSigns = _mm256_or_si256(rangeSigns, _mm256_add_epi32(x[k], offset));
      rangeSigns = _mm256_or_si256(rangeSigns, _mm256_add_epi32(y[k], offset));
    }
  }
  const unsigned scalarLanes = laneBits(rangeSigns) & live;

  // Signed area in int64, as setupTriangle: dx01 * dy20 - dx20 * dy01.
  const __m256i dx01 = _mm256_sub_epi32(x[0], x[1]), dy01 = _mm256_sub_epi32(y[0], y[1]);
  const __m256i dx20 = _mm256_sub_epi32(x[2], x[0]), dy20 = _mm256_sub_epi32(y[2], y[0]);
  const Wide signedArea = subWide(mulWide(dx01, dy20), mulWide(dx20, dy01));
  const Wide neg64 = {_mm256_cmpgt_epi64(zero, signedArea.even),
                      _mm256_cmpgt_epi64(zero, signedArea.odd)};
  const __m256i negative = narrowMask(neg64.even, neg64.odd);
  const __m256i zeroArea = narrowMask(_mm256_cmpeq_epi64(signedArea.even, zero),
                                      _mm256_cmpeq_epi64(signedArea.odd, zero));
  // |area|: (a ^ s) - s with s the sign mask.
  const Wide area = {_mm256_sub_epi64(_mm256_xor_si256(signedArea.even, neg64.even), neg64.even),
                     _mm256_sub_epi64(_mm256_xor_si256(signedArea.odd, neg64.odd), neg64.odd)};

  // Clockwise lanes take the setup order (v1, v0, v2).
  {
    const __m256i x0 = x[0], y0 = y[0];
    x[0] = _mm256_blendv_epi8(x[0], x[1], negative);
    y[0] = _mm256_blendv_epi8(y[0], y[1], negative);
    x[1] = _mm256_blendv_epi8(x[1], x0, negative);
    y[1] = _mm256_blendv_epi8(y[1], y0, negative);
  }

  Lanes l;
  storeWide(l.area, area);

  // Pixel box, as setupTriangle.
  constexpr int adj = kBottomEdgeRule ? 1 : 0;
  const __m256i minX =
      _mm256_max_epi32(_mm256_srai_epi32(min3(x[0], x[1], x[2]), kFixedOrder), zero);
  const __m256i maxX = _mm256_min_epi32(
      _mm256_srai_epi32(_mm256_sub_epi32(max3(x[0], x[1], x[2]), _mm256_set1_epi32(1)),
                        kFixedOrder),
      _mm256_set1_epi32(width - 1));
  const __m256i minY = _mm256_max_epi32(
      _mm256_srai_epi32(_mm256_add_epi32(min3(y[0], y[1], y[2]), _mm256_set1_epi32(adj)),
                        kFixedOrder),
      zero);
  const __m256i maxY = _mm256_min_epi32(
      _mm256_srai_epi32(_mm256_add_epi32(max3(y[0], y[1], y[2]), _mm256_set1_epi32(adj - 1)),
                        kFixedOrder),
      _mm256_set1_epi32(height - 1));
  const __m256i rejected = _mm256_or_si256(
      zeroArea, _mm256_or_si256(_mm256_cmpgt_epi32(minX, maxX), _mm256_cmpgt_epi32(minY, maxY)));
  const unsigned vectorAccepted = ~laneBits(rejected) & live & ~scalarLanes;
  store(l.minX, minX);
  store(l.maxX, maxX);
  store(l.minY, minY);
  store(l.maxY, maxY);

  // Edges with the fill bias, and the extents for the int32 bound.
  __m256i extentX = zero, extentY = zero;  // largest |dcdy|, |dcdx|
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const __m256i dcdx = _mm256_sub_epi32(y[i], y[j]);
    const __m256i dcdy = _mm256_sub_epi32(x[i], x[j]);
    storeWide(l.c[i], subWide(mulWide(dcdx, x[i]), mulWide(dcdy, y[i])));
    const __m256i horizontalOwner =
        kBottomEdgeRule ? _mm256_cmpgt_epi32(zero, dcdy) : _mm256_cmpgt_epi32(dcdy, zero);
    const __m256i owns =
        _mm256_or_si256(_mm256_cmpgt_epi32(zero, dcdx),
                        _mm256_and_si256(_mm256_cmpeq_epi32(dcdx, zero), horizontalOwner));
    store(l.dcdx[i], dcdx);
    store(l.dcdy[i], dcdy);
    store(l.bias[i], _mm256_srli_epi32(owns, 31));
    extentX = _mm256_max_epi32(extentX, _mm256_abs_epi32(dcdy));
    extentY = _mm256_max_epi32(extentY, _mm256_abs_epi32(dcdx));
  }

  // edgeValuesFitInt32: both extents <= INT32_MAX / 256, then 2xy + 256 (x + y) <= INT32_MAX
  // in int64. Where the first holds, x, y < 2^23: xy < 2^46 and 256 (x + y) < 2^32, so the
  // sum is exact; 256 (x + y) is taken as unsigned 32-bit when widened.
  {
    constexpr std::int32_t kLimit = std::numeric_limits<std::int32_t>::max();
    const __m256i extentLimit = _mm256_set1_epi32(kLimit / kFixedOne);
    const __m256i tooWide = _mm256_or_si256(_mm256_cmpgt_epi32(extentX, extentLimit),
                                            _mm256_cmpgt_epi32(extentY, extentLimit));
    const __m256i linear = _mm256_slli_epi32(_mm256_add_epi32(extentX, extentY), kFixedOrder);
    const __m256i low32 = _mm256_set1_epi64x(0xFFFFFFFFll);
    const Wide product = mulWide(extentX, extentY);
    const __m256i boundEven =
        _mm256_add_epi64(_mm256_slli_epi64(product.even, 1), _mm256_and_si256(linear, low32));
    const __m256i boundOdd =
        _mm256_add_epi64(_mm256_slli_epi64(product.odd, 1), _mm256_srli_epi64(linear, 32));
    const __m256i limit = _mm256_set1_epi64x(kLimit);
    const __m256i over =
        narrowMask(_mm256_cmpgt_epi64(boundEven, limit), _mm256_cmpgt_epi64(boundOdd, limit));
    store(l.int32Edges, _mm256_andnot_si256(_mm256_or_si256(tooWide, over), _mm256_set1_epi32(1)));
  }

  // Depth plane from the unsnapped floats in setup order, the operations of setupTriangle
  // in its order.
  {
    __m256 px[3], py[3], pz[3];
    for (int k = 0; k < 3; ++k) {
      px[k] = _mm256_load_ps(in.x[k]);
      py[k] = _mm256_load_ps(in.y[k]);
      pz[k] = _mm256_load_ps(in.z[k]);
    }
    swapFirstTwo(px, negative);
    swapFirstTwo(py, negative);
    swapFirstTwo(pz, negative);
    const __m256 dx01f = _mm256_sub_ps(px[0], px[1]), dy01f = _mm256_sub_ps(py[0], py[1]);
    const __m256 dx20f = _mm256_sub_ps(px[2], px[0]), dy20f = _mm256_sub_ps(py[2], py[0]);
    const __m256 ooa =
        _mm256_div_ps(_mm256_set1_ps(1.0f),
                      _mm256_sub_ps(_mm256_mul_ps(dx01f, dy20f), _mm256_mul_ps(dy01f, dx20f)));
    const __m256 dx20o = _mm256_mul_ps(dx20f, ooa), dy20o = _mm256_mul_ps(dy20f, ooa);
    const __m256 dx01o = _mm256_mul_ps(dx01f, ooa), dy01o = _mm256_mul_ps(dy01f, ooa);
    const __m256 dz01 = _mm256_sub_ps(pz[0], pz[1]), dz20 = _mm256_sub_ps(pz[2], pz[0]);
    __m256 dzdx = _mm256_sub_ps(_mm256_mul_ps(dz01, dy20o), _mm256_mul_ps(dz20, dy01o));
    __m256 dzdy = _mm256_sub_ps(_mm256_mul_ps(dz20, dx01o), _mm256_mul_ps(dz01, dx20o));
    const __m256 half = _mm256_set1_ps(0.5f);
    const __m256 x0c = _mm256_sub_ps(px[0], half), y0c = _mm256_sub_ps(py[0], half);
    __m256 z0 =
        _mm256_sub_ps(pz[0], _mm256_add_ps(_mm256_mul_ps(dzdx, x0c), _mm256_mul_ps(dzdy, y0c)));
    // The constant-depth fallback where the plane is not finite.
    const __m256i fallback =
        _mm256_or_si256(nonFinite(z0), _mm256_or_si256(nonFinite(dzdx), nonFinite(dzdy)));
    const __m256 mean =
        _mm256_div_ps(_mm256_add_ps(_mm256_add_ps(pz[0], pz[1]), pz[2]), _mm256_set1_ps(3.0f));
    z0 = blendFloat(z0, mean, fallback);
    dzdx = blendFloat(dzdx, _mm256_setzero_ps(), fallback);
    dzdy = blendFloat(dzdy, _mm256_setzero_ps(), fallback);
    _mm256_store_ps(l.z0, z0);
    _mm256_store_ps(l.dzdx, dzdx);
    _mm256_store_ps(l.dzdy, dzdy);
  }

  for (unsigned m = vectorAccepted; m != 0; m &= m - 1) {
    const int i = __builtin_ctz(m);
    const int half = i & 1, slot = i >> 1;
    RasterTriangle& t = out[i];
    for (int k = 0; k < 3; ++k) {
      EdgePlane& e = t.edge[k];
      e.c = l.c[k][half][slot];
      e.bias = l.bias[k][i];
      e.dcdx = l.dcdx[k][i];
      e.dcdy = l.dcdy[k][i];
    }
    t.area = l.area[half][slot];
    t.minX = l.minX[i];
    t.maxX = l.maxX[i];
    t.minY = l.minY[i];
    t.maxY = l.maxY[i];
    t.z0 = l.z0[i];
    t.dzdx = l.dzdx[i];
    t.dzdy = l.dzdy[i];
    t.int32Edges = l.int32Edges[i] != 0;
  }
  unsigned accepted = vectorAccepted;
  unsigned swappedBits = laneBits(negative) & vectorAccepted;

  for (unsigned m = scalarLanes; m != 0; m &= m - 1) {
    const int i = __builtin_ctz(m);
    const std::array<WindowVertex, 3> v{{{in.x[0][i], in.y[0][i], in.z[0][i]},
                                         {in.x[1][i], in.y[1][i], in.z[1][i]},
                                         {in.x[2][i], in.y[2][i], in.z[2][i]}}};
    std::array<int, 3> order;
    if (!setupTriangle(v, width, height, out[i], order)) continue;
    accepted |= 1u << i;
    int first;
    std::memcpy(&first, &order, sizeof first);  // order[0], without instantiating operator[] here
    if (first == 1) swappedBits |= 1u << i;
  }
  *swapped = swappedBits;
  return accepted;
}

}  // namespace phongdiff::software
