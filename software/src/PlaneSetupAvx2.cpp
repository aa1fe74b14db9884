#include "PlaneSetupAvx2.hpp"

#include <immintrin.h>

#include <cstddef>

#include "LaneTranspose.hpp"

namespace phongdiff::software {

namespace {

// This file is compiled with -mavx2: no std:: inline template of a header (std::array's
// operator[] included) that baseline code could end up calling through the copy made here.
// Vector constants are built inside the functions (one at namespace scope would be
// initialised with AVX2 code at start-up on any CPU).

// The stores below write ShadeTriangle<float>'s bytes directly: oow, originX, originY and
// the nine attribute planes are 32 consecutive floats from offset 0.
static_assert(offsetof(Plane<float>, a0) == 0 && offsetof(Plane<float>, dadx) == 4 &&
              offsetof(Plane<float>, dady) == 8 && sizeof(Plane<float>) == 12);
static_assert(offsetof(ShadeTriangle<float>, oow) == 0 &&
              offsetof(ShadeTriangle<float>, originX) == 12 &&
              offsetof(ShadeTriangle<float>, originY) == 16 &&
              offsetof(ShadeTriangle<float>, attr) == 20 &&
              sizeof(ShadeTriangle<float>::attr) == 9 * sizeof(Plane<float>) &&
              offsetof(ShadeTriangle<float>, flat) == 128);
// packPlaneInputs8Avx2 reads ScreenVertex<float>'s window x, y, z and iw as one 16-byte
// piece and a varying as three floats.
static_assert(offsetof(ScreenVertex<float>, window) == 0 &&
              offsetof(ScreenVertex<float>, iw) == 12 && sizeof(ScreenVertex<float>) == 16);
static_assert(sizeof(scene::Vec3<float>) == 3 * sizeof(float));
static_assert(kColour == 0 && kGouraudVaryings == 1);  // gouraud's planes: floats 5 to 13

// PlaneSetup's per-triangle terms, eight lanes. degenerate is all ones where ooa is not
// finite.
struct Setup {
  __m256 dx20o, dy20o, dx01o, dy01o, x0c, y0c, degenerate;
};

Setup makeSetup(const PlaneInputs8& in) {
  const __m256 x0 = _mm256_load_ps(in.x[0]), x1 = _mm256_load_ps(in.x[1]),
               x2 = _mm256_load_ps(in.x[2]);
  const __m256 y0 = _mm256_load_ps(in.y[0]), y1 = _mm256_load_ps(in.y[1]),
               y2 = _mm256_load_ps(in.y[2]);
  // PlaneSetup's operations, operands in its order (NaN operands propagate the first one's
  // payload, so even the order of a commutative operation's operands is kept).
  const __m256 dx01 = _mm256_sub_ps(x0, x1), dy01 = _mm256_sub_ps(y0, y1);
  const __m256 dx20 = _mm256_sub_ps(x2, x0), dy20 = _mm256_sub_ps(y2, y0);
  const __m256 ooa = _mm256_div_ps(
      _mm256_set1_ps(1.0f), _mm256_sub_ps(_mm256_mul_ps(dx01, dy20), _mm256_mul_ps(dy01, dx20)));
  // !isfinite: the exponent bits all set.
  const __m256i exponent = _mm256_set1_epi32(0x7F800000);
  const __m256i degenerate =
      _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_castps_si256(ooa), exponent), exponent);
  const __m256 half = _mm256_set1_ps(0.5f);
  return {_mm256_mul_ps(dx20, ooa),       _mm256_mul_ps(dy20, ooa), _mm256_mul_ps(dx01, ooa),
          _mm256_mul_ps(dy01, ooa),       _mm256_sub_ps(x0, half),  _mm256_sub_ps(y0, half),
          _mm256_castsi256_ps(degenerate)};
}

// PlaneSetup::operator()(a0, a1, a2) into a0, dadx, dady.
template <bool Relative>
inline void plane(const Setup& s, __m256 a0, __m256 a1, __m256 a2, __m256* row) {
  const __m256 da01 = _mm256_sub_ps(a0, a1), da20 = _mm256_sub_ps(a2, a0);
  const __m256 dadx = _mm256_sub_ps(_mm256_mul_ps(da01, s.dy20o), _mm256_mul_ps(da20, s.dy01o));
  const __m256 dady = _mm256_sub_ps(_mm256_mul_ps(da20, s.dx01o), _mm256_mul_ps(da01, s.dx20o));
  __m256 c = a0;
  if constexpr (!Relative)
    c = _mm256_sub_ps(a0, _mm256_add_ps(_mm256_mul_ps(dadx, s.x0c), _mm256_mul_ps(dady, s.y0c)));
  // The degenerate plane {a0, +0, +0}.
  const __m256 zero = _mm256_setzero_ps();
  row[0] = _mm256_blendv_ps(c, a0, s.degenerate);
  row[1] = _mm256_blendv_ps(dadx, zero, s.degenerate);
  row[2] = _mm256_blendv_ps(dady, zero, s.degenerate);
}

// The plane of varying component value[a][c] times 1/w.
template <bool Relative>
inline void attributePlane(const Setup& s, const PlaneInputs8& in, const __m256 (&oow)[3], int a,
                           int c, __m256* row) {
  plane<Relative>(s, _mm256_mul_ps(_mm256_load_ps(in.value[a][c][0]), oow[0]),
                  _mm256_mul_ps(_mm256_load_ps(in.value[a][c][1]), oow[1]),
                  _mm256_mul_ps(_mm256_load_ps(in.value[a][c][2]), oow[2]), row);
}

// The first five floats of a ShadeTriangle<float>, in rows: oow's plane, then the origin.
template <bool Relative>
inline void head(const Setup& s, const __m256 (&oow)[3], const __m256 origin[2], __m256* row) {
  plane<Relative>(s, oow[0], oow[1], oow[2], row);
  row[3] = origin[0];
  row[4] = origin[1];
}

inline unsigned char* bytesOf(ShadeTriangle<float>* t) {
  return reinterpret_cast<unsigned char*>(t);
}

// Phong: all 32 floats from offset 0, in four full-width stores per triangle.
template <bool Relative>
void phongPlanes(const Setup& s, const PlaneInputs8& in, const __m256 (&oow)[3], __m256 origin[2],
                 int count, ShadeTriangle<float>* out) {
  __m256 row[32];
  head<Relative>(s, oow, origin, row);
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c)
      attributePlane<Relative>(s, in, oow, a, c, row + 5 + 3 * (3 * a + c));
  for (int b = 0; b < 4; ++b) {
    __m256 col[8];
    transpose8x8(row + 8 * b, col);
    for (int i = 0; i < count; ++i)
      _mm256_storeu_ps(reinterpret_cast<float*>(bytesOf(out + i) + 32 * b), col[i]);
  }
}

// Gouraud: oow, the origin and the colour planes, the first 14 floats (56 bytes); the
// position and normal planes after them are left alone.
template <bool Relative>
void gouraudPlanes(const Setup& s, const PlaneInputs8& in, const __m256 (&oow)[3], __m256 origin[2],
                   int count, ShadeTriangle<float>* out) {
  __m256 row[16];
  head<Relative>(s, oow, origin, row);
  for (int c = 0; c < 3; ++c) attributePlane<Relative>(s, in, oow, kColour, c, row + 5 + 3 * c);
  row[14] = row[15] = _mm256_setzero_ps();  // not stored
  __m256 head[8], tail[8];
  transpose8x8(row, head);
  transpose8x8(row + 8, tail);
  for (int i = 0; i < count; ++i) {
    float* p = reinterpret_cast<float*>(bytesOf(out + i));
    _mm256_storeu_ps(p, head[i]);
    _mm_storeu_ps(p + 8, _mm256_castps256_ps128(tail[i]));
    _mm_storel_pi(reinterpret_cast<__m64*>(p + 12), _mm256_extractf128_ps(tail[i], 1));
  }
}

template <bool Relative>
void planes8(const PlaneInputs8& in, int count, int varyings, ShadeTriangle<float>* out) {
  const Setup s = makeSetup(in);
  const __m256 oow[3] = {_mm256_load_ps(in.oow[0]), _mm256_load_ps(in.oow[1]),
                         _mm256_load_ps(in.oow[2])};
  __m256 origin[2] = {_mm256_setzero_ps(), _mm256_setzero_ps()};
  if constexpr (Relative) {
    origin[0] = s.x0c;
    origin[1] = s.y0c;
  }
  if (varyings == kGouraudVaryings)
    gouraudPlanes<Relative>(s, in, oow, origin, count, out);
  else
    phongPlanes<Relative>(s, in, oow, origin, count, out);
}

// Four floats of eight lanes, v[i] = {f0, f1, f2, f3} of lane i, into rows: lane i of f[j] is
// f_j of lane i.
struct Quads8 {
  __m256 f[4];
};

inline Quads8 transposeQuads(const __m128 (&v)[8]) {
  __m256 r[4];
  for (int i = 0; i < 4; ++i)
    r[i] = _mm256_insertf128_ps(_mm256_castps128_ps256(v[i]), v[i + 4], 1);
  const __m256 t0 = _mm256_unpacklo_ps(r[0], r[1]), t1 = _mm256_unpackhi_ps(r[0], r[1]);
  const __m256 t2 = _mm256_unpacklo_ps(r[2], r[3]), t3 = _mm256_unpackhi_ps(r[2], r[3]);
  return {{_mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0)),
           _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2)),
           _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0)),
           _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2))}};
}

}  // namespace

void packPlaneInputs8Avx2(const ScreenVertex<float>* const (&screen)[3][8],
                          const scene::Vec3<float>* const (&attr)[3][3][8], int count, int varyings,
                          bool perspective, PlaneInputs8& out) {
  const __m256 one = _mm256_set1_ps(1.0f);
  // x, y, z: the first three floats only (a varying may end its allocation).
  const __m128i xyz = _mm_setr_epi32(-1, -1, -1, 0);
  for (int k = 0; k < 3; ++k) {
    __m128 v[8];
    for (int i = 0; i < 8; ++i)
      v[i] = _mm_loadu_ps(reinterpret_cast<const float*>(screen[k][i < count ? i : 0]));
    const Quads8 q = transposeQuads(v);  // window x, y, z, iw
    _mm256_store_ps(out.x[k], q.f[0]);
    _mm256_store_ps(out.y[k], q.f[1]);
    _mm256_store_ps(out.oow[k], perspective ? q.f[3] : one);
  }
  for (int a = 0; a < varyings; ++a)
    for (int k = 0; k < 3; ++k) {
      __m128 v[8];
      for (int i = 0; i < 8; ++i)
        v[i] = _mm_maskload_ps(reinterpret_cast<const float*>(attr[a][k][i < count ? i : 0]), xyz);
      const Quads8 q = transposeQuads(v);
      for (int c = 0; c < 3; ++c) _mm256_store_ps(out.value[a][c][k], q.f[c]);
    }
}

void planes8Avx2(const PlaneInputs8& in, int count, int varyings, bool relative,
                 ShadeTriangle<float>* out) {
  if (count <= 0) return;
  if (count > 8) count = 8;
  if (relative)
    planes8<true>(in, count, varyings, out);
  else
    planes8<false>(in, count, varyings, out);
}

}  // namespace phongdiff::software
