#include "BandShaderAvx2.hpp"

#include <array>
#include <cstddef>
#include <limits>

#include "phongdiff/scene/Float8.hpp"
#include "phongdiff/software/FillConvention.hpp"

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
  alignas(32) std::int32_t tri[8] = {};
};

// The fields the pass reads (1/w, origin, the nine varying planes) are the first 32
// floats of a row: four 8-float loads per lane reach them all.
constexpr int kFields = 32;
static_assert(kOow == 0 && kOriginX == 3 && kOriginY == 4 && kAttr == 5);
static_assert(kAttr + 9 * kPlaneFloats == kFields && kRowFloats >= kFields);

// Columns j of the 8x8 block whose row i is rows[i]: out[j] holds rows[i][j] in lane i.
void transpose8(const __m256 (&r)[8], Float8* out) {
  const __m256 t0 = _mm256_unpacklo_ps(r[0], r[1]), t1 = _mm256_unpackhi_ps(r[0], r[1]);
  const __m256 t2 = _mm256_unpacklo_ps(r[2], r[3]), t3 = _mm256_unpackhi_ps(r[2], r[3]);
  const __m256 t4 = _mm256_unpacklo_ps(r[4], r[5]), t5 = _mm256_unpackhi_ps(r[4], r[5]);
  const __m256 t6 = _mm256_unpacklo_ps(r[6], r[7]), t7 = _mm256_unpackhi_ps(r[6], r[7]);
  const __m256 s0 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0));
  const __m256 s1 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2));
  const __m256 s2 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0));
  const __m256 s3 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2));
  const __m256 s4 = _mm256_shuffle_ps(t4, t6, _MM_SHUFFLE(1, 0, 1, 0));
  const __m256 s5 = _mm256_shuffle_ps(t4, t6, _MM_SHUFFLE(3, 2, 3, 2));
  const __m256 s6 = _mm256_shuffle_ps(t5, t7, _MM_SHUFFLE(1, 0, 1, 0));
  const __m256 s7 = _mm256_shuffle_ps(t5, t7, _MM_SHUFFLE(3, 2, 3, 2));
  out[0] = Float8(_mm256_permute2f128_ps(s0, s4, 0x20));
  out[1] = Float8(_mm256_permute2f128_ps(s1, s5, 0x20));
  out[2] = Float8(_mm256_permute2f128_ps(s2, s6, 0x20));
  out[3] = Float8(_mm256_permute2f128_ps(s3, s7, 0x20));
  out[4] = Float8(_mm256_permute2f128_ps(s0, s4, 0x31));
  out[5] = Float8(_mm256_permute2f128_ps(s1, s5, 0x31));
  out[6] = Float8(_mm256_permute2f128_ps(s2, s6, 0x31));
  out[7] = Float8(_mm256_permute2f128_ps(s3, s7, 0x31));
}

// The triangles' data: field `at` of row tri[i] in lane i. Loaded row by row and
// transposed (measured faster than 32 vpgatherdps); when all eight lanes are of one
// triangle (Uniform), that triangle's field broadcast.
template <bool Uniform>
class Rows {
 public:
  Rows(const ShadeInputs<float>& in, const Batch& b) {
    const float* base = reinterpret_cast<const float*>(in.shade.data());
    if constexpr (Uniform) {
      first_ = base + static_cast<std::ptrdiff_t>(b.tri[0]) * kRowFloats;
    } else {
      for (int k = 0; k < kFields; k += 8) {
        __m256 r[8];
        for (int i = 0; i < 8; ++i)
          r[i] = _mm256_loadu_ps(base + static_cast<std::ptrdiff_t>(b.tri[i]) * kRowFloats + k);
        transpose8(r, &fields_[k]);
      }
    }
  }
  Float8 at(int field) const {
    if constexpr (Uniform) return Float8(first_[field]);
    return fields_[field];
  }

 private:
  const float* first_ = nullptr;
  std::array<Float8, Uniform ? 1 : kFields> fields_;
};

// Plane::at and varyingAt of ShadeTriangle.hpp, in eight lanes with the same operations.
template <class Rows>
Float8 planeAt(const Rows& rows, int first, Float8 u, Float8 v) {
  return (rows.at(first) + rows.at(first + 1) * u) + rows.at(first + 2) * v;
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
  const Rows<Uniform> rows(in, b);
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
    rowPrim[b.px[i]] = in.shade[static_cast<std::size_t>(b.tri[i])].primitive;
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
               scene::Image& image) {
  const int w = image.width;
  const __m128 background = _mm_setr_ps(in.background.r, in.background.g, in.background.b, 0.0f);
  constexpr int kAhead = 8;
  Batch b;
  std::int32_t lastTriangle = -1, lastObject = -1;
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
        lastObject = in.shade[static_cast<std::size_t>(i)].object;
      }
      const std::int32_t object = lastObject;
      if (b.count > 0 && object != b.object) shadeBatch<Perspective>(in, b, py, out, prim);
      b.object = object;
      b.px[b.count] = px;
      b.tri[b.count] = i;
      if (++b.count == 8) shadeBatch<Perspective>(in, b, py, out, prim);
    }
    if (b.count > 0) shadeBatch<Perspective>(in, b, py, out, prim);
  }
}

}  // namespace

bool avx2CanShade(const ShadeInputs<float>& in) {
  return in.shade.size() <=
         static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max() / kRowFloats);
}

void shadePhongRowsAvx2(const ShadeInputs<float>& in, scene::Interpolation interpolation, int y0,
                        int y1, const std::int32_t* winner, scene::Image& image) {
  return interpolation == scene::Interpolation::Perspective
             ? shadeRows<true>(in, y0, y1, winner, image)
             : shadeRows<false>(in, y0, y1, winner, image);
}

}  // namespace phongdiff::software
