#include "BandShaderAvx2.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "FillConvention.hpp"
#include "LaneTranspose.hpp"
#include "phongdiff/scene/Float8.hpp"

namespace phongdiff::software {

namespace {

using scene::Float8;
using scene::Vec3x8;

// ShadeTriangle<float> as rows of floats: lane i of a gather reads row tri[i].
constexpr int kRowFloats = static_cast<int>(sizeof(ShadeTriangle<float>) / sizeof(float));
static_assert(sizeof(ShadeTriangle<float>) % sizeof(float) == 0);
constexpr int floatIndex(std::size_t byteOffset) {
  return static_cast<int>(byteOffset / sizeof(float));
}
constexpr int kOow = floatIndex(offsetof(ShadeTriangle<float>, oow));
constexpr int kOriginX = floatIndex(offsetof(ShadeTriangle<float>, originX));
constexpr int kOriginY = floatIndex(offsetof(ShadeTriangle<float>, originY));
constexpr int kAttr = floatIndex(offsetof(ShadeTriangle<float>, attr));
constexpr int kPlaneFloats = static_cast<int>(sizeof(Plane<float>) / sizeof(float));
static_assert(sizeof(Plane<float>) == 3 * sizeof(float));
static_assert(sizeof(ShadeTriangle<float>::attr) == 9 * sizeof(Plane<float>));

// Up to eight covered pixels of one row and one object; unused lanes repeat the last.
struct Batch {
  int count = 0;
  std::int32_t object = -1;
  alignas(32) std::int32_t px[8] = {};
  const ShadeTriangle<float>* tri[8] = {};  // looked up once per run of one triangle
};

// The fields the pass reads (1/w, origin, the nine varying planes) are the first 32
// floats of a row: four 8-float loads per lane reach them all.
constexpr int kFields = 32;
static_assert(kOow == 0 && kOriginX == 3 && kOriginY == 4 && kAttr == 5);
static_assert(kAttr + 9 * kPlaneFloats == kFields && kRowFloats >= kFields);

// Columns j of the 8x8 block whose row i is rows[i]: out[j] holds rows[i][j] in lane i.
// Inlined: as a call its 16 vectors went through memory.
[[gnu::always_inline]] inline void transpose8(const __m256 (&r)[8], Float8* out) {
  __m256 c[8];
  transpose8x8(r, c);
  for (int j = 0; j < 8; ++j) out[j] = Float8(c[j]);
}

// The triangles' data: field `at` of triangle row[i] in lane i. Loaded row by row and
// transposed (measured faster than 32 vpgatherdps), only the 8-float blocks whose bit is
// in Blocks; when all eight lanes are of one triangle (Uniform), that triangle's field
// broadcast.
constexpr unsigned kAllBlocks = 0xf;
// 1/w, the origin and the colour planes (blocks 0 and 1): what gouraud reads.
constexpr unsigned kGouraudBlocks = 0x3;
static_assert(kAttr + (kColour + 1) * 3 * kPlaneFloats <= 16);

template <bool Uniform, unsigned Blocks = kAllBlocks>
class Rows {
 public:
  explicit Rows(const float* const (&row)[8]) {
    if constexpr (Uniform) {
      first_ = row[0];
    } else {
      for (int k = 0; k < kFields; k += 8) {
        if (!(Blocks & (1u << (k / 8)))) continue;
        __m256 r[8];
        for (int i = 0; i < 8; ++i) r[i] = _mm256_loadu_ps(row[i] + k);
        transpose8(r, &fields_[static_cast<std::size_t>(k)]);
      }
    }
  }
  Float8 at(int field) const {
    if constexpr (Uniform) return Float8(first_[field]);
    return fields_[static_cast<std::size_t>(field)];
  }

 private:
  const float* first_ = nullptr;
  std::array<Float8, Uniform ? 1 : kFields> fields_;
};

const float* rowOf(const ShadeInputs<float>& in, std::int32_t triangle) {
  return reinterpret_cast<const float*>(&in.shade[triangle]);
}

// Plane::at and varyingAt of ShadeTriangle.hpp, in eight lanes with the same operations.
template <class Rows>
Float8 planeAt(const Rows& rows, int first, Float8 u, Float8 v) {
  const __m256 a = _mm256_fmadd_ps(rows.at(first + 1).v, u.v, rows.at(first).v);
  return Float8(_mm256_fmadd_ps(rows.at(first + 2).v, v.v, a));
}

template <bool Perspective, class Rows>
Vec3x8 varyingAt(const Rows& rows, int slot, Float8 u, Float8 v, Float8 w) {
  const int first = kAttr + slot * 3 * kPlaneFloats;
  const Vec3x8 a(planeAt(rows, first, u, v), planeAt(rows, first + kPlaneFloats, u, v),
                 planeAt(rows, first + 2 * kPlaneFloats, u, v));
  if constexpr (Perspective) return a * w;
  return a;
}

template <bool Perspective, bool Uniform>
void shadeLanes(const ShadeInputs<float>& in, Batch& b, int py, float* rowOut,
                std::int32_t* rowPrim) {
  const float* row[8];
  for (int i = 0; i < 8; ++i) row[i] = reinterpret_cast<const float*>(b.tri[i]);
  const Rows<Uniform> rows(row);
  // planePoint: u = px - originX, v = py - originY, w = 1 / (1/w interpolated).
  const Float8 px(_mm256_cvtepi32_ps(_mm256_load_si256(reinterpret_cast<const __m256i*>(b.px))));
  const Float8 u = px - rows.at(kOriginX);
  const Float8 v = static_cast<float>(py) - rows.at(kOriginY);
  Float8 w(1.0f);
  if constexpr (Perspective) w = 1.0f / planeAt(rows, kOow, u, v);
  const Vec3x8 p = varyingAt<Perspective>(rows, kPosition, u, v, w);
  const Vec3x8 n =
      scene::safeNormalizeLanes<Float8>(varyingAt<Perspective>(rows, kNormal, u, v, w));
  const Vec3x8 colour = varyingAt<Perspective>(rows, kColour, u, v, w);
  const Vec3x8 c = scene::phongShadeLanes<Float8>((*in.terms)[static_cast<std::size_t>(b.object)],
                                                  p, n, colour, Vec3x8(in.eye));
  alignas(32) float r[8], g[8], bl[8];
  c.x.store(r);
  c.y.store(g);
  c.z.store(bl);
  for (int i = 0; i < b.count; ++i) {
    float* out = rowOut + 4 * static_cast<std::ptrdiff_t>(b.px[i]);
    out[0] = r[i];
    out[1] = g[i];
    out[2] = bl[i];
    out[3] = 1.0f;
    rowPrim[b.px[i]] = b.tri[i]->primitive;
  }
}

template <bool Perspective>
void shadeBatch(const ShadeInputs<float>& in, Batch& b, int py, float* rowOut,
                std::int32_t* rowPrim) {
  bool uniform = true;
  for (int i = 1; i < b.count; ++i) uniform = uniform && b.tri[i] == b.tri[0];
  for (int i = b.count; i < 8; ++i) {
    b.px[i] = b.px[b.count - 1];
    b.tri[i] = b.tri[b.count - 1];
  }
  if (uniform)
    shadeLanes<Perspective, true>(in, b, py, rowOut, rowPrim);
  else
    shadeLanes<Perspective, false>(in, b, py, rowOut, rowPrim);
  b.count = 0;
}

template <bool Perspective>
void shadeRows(const ShadeInputs<float>& in, int y0, int y1, const std::int32_t* winner,
               core::Image& image) {
  const int w = image.width;
  const __m128 background = _mm_setr_ps(in.background.r, in.background.g, in.background.b, 0.0f);
  constexpr int kAhead = 8;
  Batch b;
  std::int32_t lastTriangle = -1, lastObject = -1;
  const ShadeTriangle<float>* last = nullptr;
  for (int py = y0; py < y1; ++py) {
    const int row = kFramebufferYZeroTop ? py : image.height - 1 - py;
    float* out = image.pixel(0, row);
    std::int32_t* prim = image.primitive.data() + static_cast<std::size_t>(row) * w;
    const std::int32_t* win = winner + static_cast<std::size_t>(py - y0) * w;
    for (int px = 0; px < w; ++px) {
      const std::int32_t i = win[px];
      if (i < 0) {  // background: no shading work
        _mm_storeu_ps(out + 4 * static_cast<std::ptrdiff_t>(px), background);
        prim[px] = -1;
        continue;
      }
      if (i != lastTriangle) {  // neighbours mostly share a triangle: read it once
        // The triangles are met in no order: fetch the one a few pixels ahead meanwhile.
        if (px + kAhead < w && win[px + kAhead] >= 0)
          _mm_prefetch(reinterpret_cast<const char*>(&in.shade[win[px + kAhead]]), _MM_HINT_T0);
        lastTriangle = i;
        last = &in.shade[i];
        lastObject = last->object;
      }
      const std::int32_t object = lastObject;
      if (b.count > 0 && object != b.object) shadeBatch<Perspective>(in, b, py, out, prim);
      b.object = object;
      b.px[b.count] = px;
      b.tri[b.count] = last;
      if (++b.count == 8) shadeBatch<Perspective>(in, b, py, out, prim);
    }
    if (b.count > 0) shadeBatch<Perspective>(in, b, py, out, prim);
  }
}

bool aligned16(const void* p) {
  return (reinterpret_cast<std::uintptr_t>(p) & 15u) == 0;
}

// Eight pixels (r, g, b, a in lane i: pixel i) into RGBA order at out, the first count.
void storePixels(float* out, Float8 r, Float8 g, Float8 b, Float8 a, int count) {
  const __m256 rg0 = _mm256_unpacklo_ps(r.v, g.v), rg1 = _mm256_unpackhi_ps(r.v, g.v);
  const __m256 ba0 = _mm256_unpacklo_ps(b.v, a.v), ba1 = _mm256_unpackhi_ps(b.v, a.v);
  const __m256 p04 = _mm256_shuffle_ps(rg0, ba0, _MM_SHUFFLE(1, 0, 1, 0));
  const __m256 p15 = _mm256_shuffle_ps(rg0, ba0, _MM_SHUFFLE(3, 2, 3, 2));
  const __m256 p26 = _mm256_shuffle_ps(rg1, ba1, _MM_SHUFFLE(1, 0, 1, 0));
  const __m256 p37 = _mm256_shuffle_ps(rg1, ba1, _MM_SHUFFLE(3, 2, 3, 2));
  const __m256 o[4] = {
      _mm256_permute2f128_ps(p04, p15, 0x20), _mm256_permute2f128_ps(p26, p37, 0x20),
      _mm256_permute2f128_ps(p04, p15, 0x31), _mm256_permute2f128_ps(p26, p37, 0x31)};
  if (count == 8 && aligned16(out)) {
    // Streamed: the frame never reads the image back, and a cached store would first
    // read each line in (measured: a quarter of the gouraud pass). The pass ends with
    // _mm_sfence.
    for (int k = 0; k < 4; ++k) {
      _mm_stream_ps(out + 8 * k, _mm256_castps256_ps128(o[k]));
      _mm_stream_ps(out + 8 * k + 4, _mm256_extractf128_ps(o[k], 1));
    }
    return;
  }
  if (count == 8) {
    for (int k = 0; k < 4; ++k) _mm256_storeu_ps(out + 8 * k, o[k]);
    return;
  }
  alignas(32) float pixels[32];
  for (int k = 0; k < 4; ++k) _mm256_store_ps(pixels + 8 * k, o[k]);
  std::memcpy(out, pixels, static_cast<std::size_t>(count) * 4 * sizeof(float));
}

// The gouraud colour (planePoint, then varyingAt of the colour slot) in eight lanes.
template <bool Perspective, class Rows>
Vec3x8 gouraudLanes(const Rows& rows, Float8 px, Float8 py) {
  const Float8 u = px - rows.at(kOriginX);
  const Float8 v = py - rows.at(kOriginY);
  Float8 w(1.0f);
  if constexpr (Perspective) w = 1.0f / planeAt(rows, kOow, u, v);
  return varyingAt<Perspective>(rows, kColour, u, v, w);
}

// Gouraud: eight consecutive pixels of a row at a time. Where every covered pixel of the
// eight is of one triangle (most blocks), its planes are broadcast; else each lane loads
// its triangle's. Background lanes are blended in afterwards.
template <bool Perspective>
void shadeGouraudRows(const ShadeInputs<float>& in, int y0, int y1, const std::int32_t* winner,
                      core::Image& image) {
  const int w = image.width;
  const Vec3x8 background(in.background);
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (int py = y0; py < y1; ++py) {
    const int row = kFramebufferYZeroTop ? py : image.height - 1 - py;
    float* out = image.pixel(0, row);
    std::int32_t* prim = image.primitive.data() + static_cast<std::size_t>(row) * w;
    const std::int32_t* win = winner + static_cast<std::size_t>(py - y0) * w;
    const Float8 y(static_cast<float>(py));
    for (int x = 0; x < w; x += 8) {
      const int count = std::min(8, w - x);
      // Read as a vector, then lane by lane from the vector's store (scalar stores read
      // back as one vector would stall the store forwarding).
      alignas(32) std::int32_t ids[8];
      __m256i id;
      if (count == 8) {
        id = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(win + x));
      } else {
        for (int i = 0; i < 8; ++i) ids[i] = i < count ? win[x + i] : -1;
        id = _mm256_setr_epi32(ids[0], ids[1], ids[2], ids[3], ids[4], ids[5], ids[6], ids[7]);
      }
      _mm256_store_si256(reinterpret_cast<__m256i*>(ids), id);
      const __m256i none = _mm256_cmpgt_epi32(_mm256_setzero_si256(), id);
      const int noneBits = _mm256_movemask_ps(_mm256_castsi256_ps(none));
      __m256i prims = _mm256_set1_epi32(-1);
      Vec3x8 c = background;
      Float8 alpha(0.0f);
      if (noneBits != 0xff) {
        const std::int32_t fill = ids[__builtin_ctz(~noneBits & 0xff)];
        const Float8 x8(_mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_set1_epi32(x), lane)));
        const __m256i same = _mm256_or_si256(_mm256_cmpeq_epi32(id, _mm256_set1_epi32(fill)), none);
        const float* rowPtr[8];
        if (_mm256_movemask_ps(_mm256_castsi256_ps(same)) == 0xff) {
          rowPtr[0] = rowOf(in, fill);
          c = gouraudLanes<Perspective>(Rows<true>(rowPtr), x8, y);
          prims = _mm256_or_si256(_mm256_set1_epi32(in.shade[fill].primitive), none);
        } else {
          std::int32_t p[8];
          for (int i = 0; i < 8; ++i) {
            rowPtr[i] = rowOf(in, ids[i] < 0 ? fill : ids[i]);
            p[i] = ids[i] < 0 ? -1 : in.shade[ids[i]].primitive;
          }
          c = gouraudLanes<Perspective>(Rows<false, kGouraudBlocks>(rowPtr), x8, y);
          prims = _mm256_setr_epi32(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7]);
        }
        alpha = Float8(1.0f);
        if (noneBits != 0) {
          const scene::Mask8 bg{_mm256_castsi256_ps(none)};
          c = scene::Lane<Float8>::select(bg, background, c);
          alpha = scene::Lane<Float8>::select(bg, Float8(0.0f), alpha);
        }
      }
      storePixels(out + 4 * static_cast<std::ptrdiff_t>(x), c.x, c.y, c.z, alpha, count);
      if (count == 8 && aligned16(prim + x)) {
        _mm_stream_si128(reinterpret_cast<__m128i*>(prim + x), _mm256_castsi256_si128(prims));
        _mm_stream_si128(reinterpret_cast<__m128i*>(prim + x + 4),
                         _mm256_extracti128_si256(prims, 1));
      } else if (count == 8) {
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(prim + x), prims);
      } else {
        _mm256_store_si256(reinterpret_cast<__m256i*>(ids), prims);
        std::memcpy(prim + x, ids, static_cast<std::size_t>(count) * sizeof(std::int32_t));
      }
    }
  }
  _mm_sfence();  // the streamed stores are seen by whoever reads the image after the pass
}

}  // namespace

void shadePhongRowsAvx2(const ShadeInputs<float>& in, scene::Interpolation interpolation, int y0,
                        int y1, const std::int32_t* winner, core::Image& image) {
  return interpolation == scene::Interpolation::Perspective
             ? shadeRows<true>(in, y0, y1, winner, image)
             : shadeRows<false>(in, y0, y1, winner, image);
}

void shadeGouraudRowsAvx2(const ShadeInputs<float>& in, scene::Interpolation interpolation, int y0,
                          int y1, const std::int32_t* winner, core::Image& image) {
  return interpolation == scene::Interpolation::Perspective
             ? shadeGouraudRows<true>(in, y0, y1, winner, image)
             : shadeGouraudRows<false>(in, y0, y1, winner, image);
}

}  // namespace phongdiff::software
