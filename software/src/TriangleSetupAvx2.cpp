#include "TriangleSetupAvx2.hpp"

#include <immintrin.h>

#include <cstddef>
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

inline unsigned laneBits(__m256i mask) {
  return static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(mask)));
}

// The stores below write RasterTriangle's bytes directly, in 16- and 8-byte pieces.
static_assert(offsetof(EdgePlane, c) == 0 && offsetof(EdgePlane, bias) == 8 &&
              offsetof(EdgePlane, dcdx) == 16 && offsetof(EdgePlane, dcdy) == 20 &&
              sizeof(EdgePlane) == 24);
static_assert(offsetof(RasterTriangle, edge) == 0 && offsetof(RasterTriangle, area) == 72 &&
              offsetof(RasterTriangle, minX) == 80 && offsetof(RasterTriangle, maxX) == 84 &&
              offsetof(RasterTriangle, minY) == 88 && offsetof(RasterTriangle, maxY) == 92 &&
              offsetof(RasterTriangle, z0) == 96 && offsetof(RasterTriangle, dzdx) == 100 &&
              offsetof(RasterTriangle, dzdy) == 104 &&
              offsetof(RasterTriangle, int32Edges) == 108 && sizeof(bool) == 1 &&
              sizeof(RasterTriangle) == 112);

// The eight lanes' results transposed into RasterTriangle's byte layout. A 16-byte piece of
// lane i is the 128-bit half i >> 2 of quad[i & 3]; an 8-byte piece of lane i is 64-bit
// element i & 1 of that half of pair[(i >> 1) & 1].
struct Rows {
  __m256i edgeCBias[3][4];   // c, bias (int64 each)
  __m256i edgeSlopes[3][2];  // dcdx, dcdy
  __m256i area[2];
  __m256i box[4];    // minX, maxX, minY, maxY
  __m256i depth[4];  // z0, dzdx, dzdy, int32Edges as int32 0 or 1 (the bool, then padding)
};

// a, b, c, d (int32 lanes) into quads: lane i's {a_i, b_i, c_i, d_i}.
inline void transpose4(__m256i a, __m256i b, __m256i c, __m256i d, __m256i (&quad)[4]) {
  const __m256i ab0 = _mm256_unpacklo_epi32(a, b), ab1 = _mm256_unpackhi_epi32(a, b);
  const __m256i cd0 = _mm256_unpacklo_epi32(c, d), cd1 = _mm256_unpackhi_epi32(c, d);
  quad[0] = _mm256_unpacklo_epi64(ab0, cd0);
  quad[1] = _mm256_unpackhi_epi64(ab0, cd0);
  quad[2] = _mm256_unpacklo_epi64(ab1, cd1);
  quad[3] = _mm256_unpackhi_epi64(ab1, cd1);
}

// Wide values and int32 lanes b (widened as unsigned) into quads: lane i's {w_i, b_i}.
inline void interleaveWide(Wide w, __m256i b, __m256i (&quad)[4]) {
  const __m256i bEven = _mm256_and_si256(b, _mm256_set1_epi64x(0xFFFFFFFFll));
  const __m256i bOdd = _mm256_srli_epi64(b, 32);
  quad[0] = _mm256_unpacklo_epi64(w.even, bEven);
  quad[1] = _mm256_unpacklo_epi64(w.odd, bOdd);
  quad[2] = _mm256_unpackhi_epi64(w.even, bEven);
  quad[3] = _mm256_unpackhi_epi64(w.odd, bOdd);
}

// Wide values into pairs: lane i's value is element i & 1 of half i >> 2 of pair[(i >> 1) & 1].
inline void pairWide(Wide w, __m256i (&pair)[2]) {
  pair[0] = _mm256_unpacklo_epi64(w.even, w.odd);
  pair[1] = _mm256_unpackhi_epi64(w.even, w.odd);
}

template <int Half>
inline __m128i half(__m256i v) {
  if constexpr (Half == 0)
    return _mm256_castsi256_si128(v);
  else
    return _mm256_extracti128_si256(v, 1);
}

inline void store16(unsigned char* p, __m128i v) {
  _mm_storeu_si128(reinterpret_cast<__m128i*>(p), v);
}

template <int Element>
inline void store8(unsigned char* p, __m128i v) {
  if constexpr (Element == 0)
    _mm_storel_epi64(reinterpret_cast<__m128i*>(p), v);
  else
    _mm_storeh_pd(reinterpret_cast<double*>(p), _mm_castsi128_pd(v));
}

// All of lane I's RasterTriangle, padding included.
template <int I>
inline void writeLane(const Rows& r, RasterTriangle* t) {
  constexpr int kH = I >> 2, kQ = I & 3, kPr = (I >> 1) & 1, kE = I & 1;
  unsigned char* p = reinterpret_cast<unsigned char*>(t);
  for (int k = 0; k < 3; ++k) {
    store16(p + 24 * k, half<kH>(r.edgeCBias[k][kQ]));
    store8<kE>(p + 24 * k + 16, half<kH>(r.edgeSlopes[k][kPr]));
  }
  store8<kE>(p + 72, half<kH>(r.area[kPr]));
  store16(p + 80, half<kH>(r.box[kQ]));
  store16(p + 96, half<kH>(r.depth[kQ]));
}

template <bool Small>
unsigned setUp8(const WindowTriangles8& in, int count, int width, int height, RasterTriangle* out,
                unsigned* swapped, int bandY0, int bandY1, SmallTriangles8* small) {
  const unsigned live = count >= 8 ? 0xFFu : count <= 0 ? 0u : (1u << count) - 1u;
  const __m256i zero = _mm256_setzero_si256();

  const __m256 fx0 = _mm256_load_ps(in.x[0]), fx1 = _mm256_load_ps(in.x[1]),
               fx2 = _mm256_load_ps(in.x[2]);
  const __m256 fy0 = _mm256_load_ps(in.y[0]), fy1 = _mm256_load_ps(in.y[1]),
               fy2 = _mm256_load_ps(in.y[2]);
  const __m256 fz0 = _mm256_load_ps(in.z[0]), fz1 = _mm256_load_ps(in.z[1]),
               fz2 = _mm256_load_ps(in.z[2]);

  // snapToFixed: (v - 0.5) * 256, each rounded in float, then cvtps2dq.
  __m256i x[3], y[3];
  __m256i rangeSigns = zero;
  {
    const __m256 half = _mm256_set1_ps(0.5f), scale = _mm256_set1_ps(float(kFixedOne));
    const __m256i offset = _mm256_set1_epi32(kRangeOffset);
    auto snap = [&](__m256 v) {
      const __m256i s = _mm256_cvtps_epi32(_mm256_mul_ps(_mm256_sub_ps(v, half), scale));
      rangeSigns = _mm256_or_si256(rangeSigns, _mm256_add_epi32(s, offset));
      return s;
    };
    x[0] = snap(fx0);
    x[1] = snap(fx1);
    x[2] = snap(fx2);
    y[0] = snap(fy0);
    y[1] = snap(fy1);
    y[2] = snap(fy2);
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

  // Pixel box, as setupTriangle.
  constexpr int kAdj = kBottomEdgeRule ? 1 : 0;
  const __m256i minX =
      _mm256_max_epi32(_mm256_srai_epi32(min3(x[0], x[1], x[2]), kFixedOrder), zero);
  const __m256i maxX = _mm256_min_epi32(
      _mm256_srai_epi32(_mm256_sub_epi32(max3(x[0], x[1], x[2]), _mm256_set1_epi32(1)),
                        kFixedOrder),
      _mm256_set1_epi32(width - 1));
  const __m256i minY = _mm256_max_epi32(
      _mm256_srai_epi32(_mm256_add_epi32(min3(y[0], y[1], y[2]), _mm256_set1_epi32(kAdj)),
                        kFixedOrder),
      zero);
  const __m256i maxY = _mm256_min_epi32(
      _mm256_srai_epi32(_mm256_add_epi32(max3(y[0], y[1], y[2]), _mm256_set1_epi32(kAdj - 1)),
                        kFixedOrder),
      _mm256_set1_epi32(height - 1));
  const __m256i rejected = _mm256_or_si256(
      zeroArea, _mm256_or_si256(_mm256_cmpgt_epi32(minX, maxX), _mm256_cmpgt_epi32(minY, maxY)));
  const unsigned vectorAccepted = ~laneBits(rejected) & live & ~scalarLanes;

  // Edges with the fill bias, and the extents for the int32 bound.
  __m256i extentX = zero, extentY = zero;      // largest |dcdy|, |dcdx|
  __m256i edgeStart[3], edgeDx[3], edgeDy[3];  // for the small lanes
  __m256i dcdx[3], dcdy[3], owns[3];
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    dcdx[i] = _mm256_sub_epi32(y[i], y[j]);
    dcdy[i] = _mm256_sub_epi32(x[i], x[j]);
    const __m256i horizontalOwner =
        kBottomEdgeRule ? _mm256_cmpgt_epi32(zero, dcdy[i]) : _mm256_cmpgt_epi32(dcdy[i], zero);
    owns[i] = _mm256_or_si256(_mm256_cmpgt_epi32(zero, dcdx[i]),
                              _mm256_and_si256(_mm256_cmpeq_epi32(dcdx[i], zero), horizontalOwner));
    if constexpr (Small) {
      // The biased value minus one at the small box's corner (minX, ys), in int32: the
      // low 32 bits of the int64 value, which is that value where it fits (modular). The
      // fill bias minus one is 0 where the edge owns its samples, else -1 (~owns).
      const __m256i ys = _mm256_max_epi32(minY, _mm256_set1_epi32(bandY0));
      const __m256i cLow =
          _mm256_sub_epi32(_mm256_mullo_epi32(dcdx[i], x[i]), _mm256_mullo_epi32(dcdy[i], y[i]));
      const __m256i biasMinusOne = _mm256_xor_si256(owns[i], _mm256_set1_epi32(-1));
      edgeDx[i] = _mm256_sub_epi32(zero, _mm256_slli_epi32(dcdx[i], kFixedOrder));
      edgeDy[i] = _mm256_slli_epi32(dcdy[i], kFixedOrder);
      edgeStart[i] = _mm256_add_epi32(
          _mm256_add_epi32(cLow, biasMinusOne),
          _mm256_add_epi32(_mm256_mullo_epi32(edgeDy[i], ys), _mm256_mullo_epi32(edgeDx[i], minX)));
    }
    extentX = _mm256_max_epi32(extentX, _mm256_abs_epi32(dcdy[i]));
    extentY = _mm256_max_epi32(extentY, _mm256_abs_epi32(dcdx[i]));
  }

  __m256i int32Edges;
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
    int32Edges = _mm256_andnot_si256(_mm256_or_si256(tooWide, over), _mm256_set1_epi32(1));
  }

  // Depth plane from the unsnapped floats in setup order, the operations of setupTriangle
  // in its order.
  __m256 planeZ0, planeDzdx, planeDzdy;
  {
    // Named vectors, no arrays: an array of vectors taken by reference was copied through
    // the stack in 16-byte pieces and read back whole, which stalls the store forwarding.
    const __m256 p0x = blendFloat(fx0, fx1, negative), p1x = blendFloat(fx1, fx0, negative);
    const __m256 p0y = blendFloat(fy0, fy1, negative), p1y = blendFloat(fy1, fy0, negative);
    const __m256 p0z = blendFloat(fz0, fz1, negative), p1z = blendFloat(fz1, fz0, negative);
    const __m256 p2x = fx2, p2y = fy2, p2z = fz2;
    const __m256 dx01f = _mm256_sub_ps(p0x, p1x), dy01f = _mm256_sub_ps(p0y, p1y);
    const __m256 dx20f = _mm256_sub_ps(p2x, p0x), dy20f = _mm256_sub_ps(p2y, p0y);
    const __m256 ooa =
        _mm256_div_ps(_mm256_set1_ps(1.0f),
                      _mm256_sub_ps(_mm256_mul_ps(dx01f, dy20f), _mm256_mul_ps(dy01f, dx20f)));
    const __m256 dx20o = _mm256_mul_ps(dx20f, ooa), dy20o = _mm256_mul_ps(dy20f, ooa);
    const __m256 dx01o = _mm256_mul_ps(dx01f, ooa), dy01o = _mm256_mul_ps(dy01f, ooa);
    const __m256 dz01 = _mm256_sub_ps(p0z, p1z), dz20 = _mm256_sub_ps(p2z, p0z);
    __m256 dzdx = _mm256_sub_ps(_mm256_mul_ps(dz01, dy20o), _mm256_mul_ps(dz20, dy01o));
    __m256 dzdy = _mm256_sub_ps(_mm256_mul_ps(dz20, dx01o), _mm256_mul_ps(dz01, dx20o));
    const __m256 half = _mm256_set1_ps(0.5f);
    const __m256 x0c = _mm256_sub_ps(p0x, half), y0c = _mm256_sub_ps(p0y, half);
    __m256 z0 =
        _mm256_sub_ps(p0z, _mm256_add_ps(_mm256_mul_ps(dzdx, x0c), _mm256_mul_ps(dzdy, y0c)));
    // The constant-depth fallback where the plane is not finite.
    const __m256i fallback =
        _mm256_or_si256(nonFinite(z0), _mm256_or_si256(nonFinite(dzdx), nonFinite(dzdy)));
    const __m256 mean =
        _mm256_div_ps(_mm256_add_ps(_mm256_add_ps(p0z, p1z), p2z), _mm256_set1_ps(3.0f));
    z0 = blendFloat(z0, mean, fallback);
    dzdx = blendFloat(dzdx, _mm256_setzero_ps(), fallback);
    dzdy = blendFloat(dzdy, _mm256_setzero_ps(), fallback);
    planeZ0 = z0;
    planeDzdx = dzdx;
    planeDzdy = dzdy;
  }

  if constexpr (Small) {
    // Lanes whose box within the band is at most 4 x 4 and whose values fit in int32.
    const __m256i ys = _mm256_max_epi32(minY, _mm256_set1_epi32(bandY0));
    const __m256i ye = _mm256_min_epi32(maxY, _mm256_set1_epi32(bandY1 - 1));
    const __m256i lastDx = _mm256_sub_epi32(maxX, minX), lastDy = _mm256_sub_epi32(ye, ys);
    const __m256i three = _mm256_set1_epi32(3);
    const __m256i fits = _mm256_andnot_si256(
        _mm256_or_si256(_mm256_cmpgt_epi32(lastDx, three), _mm256_cmpgt_epi32(lastDy, three)),
        _mm256_cmpgt_epi32(int32Edges, zero));
    small->lanes = laneBits(fits) & vectorAccepted;
    if (small->lanes != 0) {
      // Coverage of the 16 samples as bits, and their depths as planeDepth computes them
      // clamped as clampDepth does (see the visibility pass).
      __m256i mask = zero;
      __m256 zColumn[4];
      const __m256 pxf = _mm256_cvtepi32_ps(minX);
      for (int dx = 0; dx < 4; ++dx)
        zColumn[dx] =
            _mm256_fmadd_ps(planeDzdx, _mm256_add_ps(pxf, _mm256_set1_ps(float(dx))), planeZ0);
      const __m256 one = _mm256_set1_ps(1.0f), zeroF = _mm256_setzero_ps();
      __m256i row[3] = {edgeStart[0], edgeStart[1], edgeStart[2]};
      for (int dy = 0; dy < 4; ++dy) {
        const __m256 pyf = _mm256_cvtepi32_ps(_mm256_add_epi32(ys, _mm256_set1_epi32(dy)));
        __m256i e[3] = {row[0], row[1], row[2]};
        for (int dx = 0; dx < 4; ++dx) {
          const int j = dx + 4 * dy;
          // Sign bit of the three edges' or clear: covered; bit j set then.
          const __m256i any = _mm256_or_si256(e[0], _mm256_or_si256(e[1], e[2]));
          mask = _mm256_or_si256(
              mask, _mm256_andnot_si256(_mm256_srai_epi32(any, 31), _mm256_set1_epi32(1 << j)));
          const __m256 z = _mm256_fmadd_ps(planeDzdy, pyf, zColumn[dx]);
          _mm256_store_ps(small->z[j], _mm256_min_ps(one, _mm256_max_ps(zeroF, z)));
          for (int k = 0; k < 3; ++k) e[k] = _mm256_add_epi32(e[k], edgeDx[k]);
        }
        for (int k = 0; k < 3; ++k) row[k] = _mm256_add_epi32(row[k], edgeDy[k]);
      }
      // Only samples in the box: rows 0..lastDy (none when the box misses the band) and in
      // each row columns 0..lastDx (4 bits a row; lanes that are not small are not read).
      const __m256i one32 = _mm256_set1_epi32(1);
      const __m256i rows = _mm256_max_epi32(_mm256_add_epi32(lastDy, one32), zero);
      const __m256i rowBits =
          _mm256_sub_epi32(_mm256_sllv_epi32(one32, _mm256_slli_epi32(rows, 2)), one32);
      const __m256i columns =
          _mm256_sub_epi32(_mm256_sllv_epi32(one32, _mm256_add_epi32(lastDx, one32)), one32);
      const __m256i columnBits = _mm256_or_si256(
          _mm256_or_si256(columns, _mm256_slli_epi32(columns, 4)),
          _mm256_or_si256(_mm256_slli_epi32(columns, 8), _mm256_slli_epi32(columns, 12)));
      mask = _mm256_and_si256(mask, _mm256_and_si256(rowBits, columnBits));
      _mm256_store_si256(reinterpret_cast<__m256i*>(small->mask), mask);
      const __m256i pixel =
          _mm256_add_epi32(_mm256_mullo_epi32(_mm256_sub_epi32(ys, _mm256_set1_epi32(bandY0)),
                                              _mm256_set1_epi32(width)),
                           minX);
      _mm256_store_si256(reinterpret_cast<__m256i*>(small->pixel), pixel);
    }
  }

  // Every lane below count is written, accepted or not (the others' contents are left
  // open): no branch on acceptance; small lanes are not. The lanes set up by setupTriangle
  // are overwritten below.
  unsigned write = count >= 8 ? 0xFFu : count <= 0 ? 0u : (1u << count) - 1u;
  if constexpr (Small) write &= ~small->lanes;
  if (write != 0) {
    // RasterTriangle's fields, in its byte layout: the int64 edge constants, the slopes,
    // |area|, the box and the depth plane.
    Rows rows;
    pairWide(area, rows.area);  // the area is a lone 8-byte piece
    transpose4(minX, maxX, minY, maxY, rows.box);
    for (int i = 0; i < 3; ++i) {
      const Wide c = subWide(mulWide(dcdx[i], x[i]), mulWide(dcdy[i], y[i]));
      interleaveWide(c, _mm256_srli_epi32(owns[i], 31), rows.edgeCBias[i]);
      rows.edgeSlopes[i][0] = _mm256_unpacklo_epi32(dcdx[i], dcdy[i]);
      rows.edgeSlopes[i][1] = _mm256_unpackhi_epi32(dcdx[i], dcdy[i]);
    }
    transpose4(_mm256_castps_si256(planeZ0), _mm256_castps_si256(planeDzdx),
               _mm256_castps_si256(planeDzdy), int32Edges, rows.depth);
    if (write & 1u) writeLane<0>(rows, out);
    if (write & 2u) writeLane<1>(rows, out + 1);
    if (write & 4u) writeLane<2>(rows, out + 2);
    if (write & 8u) writeLane<3>(rows, out + 3);
    if (write & 16u) writeLane<4>(rows, out + 4);
    if (write & 32u) writeLane<5>(rows, out + 5);
    if (write & 64u) writeLane<6>(rows, out + 6);
    if (write & 128u) writeLane<7>(rows, out + 7);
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

}  // namespace

unsigned setupTriangles8Avx2(const WindowTriangles8& in, int count, int width, int height,
                             RasterTriangle* out, unsigned* swapped) {
  return setUp8<false>(in, count, width, height, out, swapped, 0, 0, nullptr);
}

unsigned setupTriangles8Avx2(const WindowTriangles8& in, int count, int width, int height,
                             RasterTriangle* out, unsigned* swapped, int y0, int y1,
                             SmallTriangles8& small) {
  return setUp8<true>(in, count, width, height, out, swapped, y0, y1, &small);
}

void packWindows8Avx2(const WindowVertex* const (&v)[3][8], WindowTriangles8& out) {
  for (int k = 0; k < 3; ++k) {
    // Rows (x, y, z, next) of vertices i and i + 4 side by side, then a 4 x 4 transpose in
    // each 128-bit half: x, y and z of the eight vertices, lane i = vertex i.
    __m256 r[4];
    for (int i = 0; i < 4; ++i)
      r[i] = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(&v[k][i]->x)),
                                  _mm_loadu_ps(&v[k][i + 4]->x), 1);
    const __m256 t0 = _mm256_unpacklo_ps(r[0], r[1]), t1 = _mm256_unpackhi_ps(r[0], r[1]);
    const __m256 t2 = _mm256_unpacklo_ps(r[2], r[3]), t3 = _mm256_unpackhi_ps(r[2], r[3]);
    _mm256_store_ps(out.x[k], _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0)));
    _mm256_store_ps(out.y[k], _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2)));
    _mm256_store_ps(out.z[k], _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0)));
  }
}

}  // namespace phongdiff::software
