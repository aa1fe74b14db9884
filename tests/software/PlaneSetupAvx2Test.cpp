// The eight-lane plane setup against PlaneSetup<float> as Pipeline<float>::planes uses it,
// lane by lane and byte by byte (NaN payloads and the sign of zero included): random
// triangles of every awkward kind (coincident and collinear vertices, slivers, coordinates
// huge, tiny and of random bits), 1/w of 1 and random, varyings 0, -0, denormal, large, NaN
// and infinite, in batches of 1 to 8 lanes, both plane kinds and both shading modes. Every
// ShadeTriangle starts filled with a sentinel: the bytes the reference leaves alone must stay
// so, and so must the triangles at and past count. Each test counts that its inputs reached
// the cases it is there for.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <sys/mman.h>
#include <unistd.h>

#include "PlaneSetup.hpp"
#include "PlaneSetupAvx2.hpp"
#include "ShadeTriangle.hpp"
#include "phongdiff/software/SimdKernel.hpp"

namespace phongdiff::software {
namespace {

using Shade = ShadeTriangle<float>;
static_assert(sizeof(Shade) == 37 * sizeof(float));

// 0xA5A5A5A5: a normal negative float, unlike anything the planes of the inputs below are
// likely to hold.
constexpr unsigned char kSentinel = 0xA5;
// The NaN that x86 arithmetic makes from numbers (inf - inf, 0 * inf, 0 / 0).
constexpr std::uint32_t kDefaultNaN = 0xFFC00000u;

float fromBits(std::uint32_t b) {
  return std::bit_cast<float>(b);
}
std::uint32_t bitsOf(float f) {
  return std::bit_cast<std::uint32_t>(f);
}

// Pipeline<float>::planes' plane branch, for lane i of `in`.
void referencePlanes(const PlaneInputs8& in, int i, int varyings, bool relative, Shade& s) {
  std::array<float, 3> x, y, oow;
  for (int k = 0; k < 3; ++k) {
    x[k] = in.x[k][i];
    y[k] = in.y[k][i];
    oow[k] = in.oow[k][i];
  }
  const PlaneSetup<float> setup(x, y, relative);
  s.originX = setup.origin()[0];
  s.originY = setup.origin()[1];
  s.oow = setup(oow[0], oow[1], oow[2]);
  for (int a = 0; a < varyings; ++a)
    for (int c = 0; c < 3; ++c) {
      std::array<float, 3> val;
      for (int k = 0; k < 3; ++k) val[k] = in.value[a][c][k][i] * oow[k];
      s.attr[a][c] = setup(val[0], val[1], val[2]);
    }
}

// The name of float `word` of a ShadeTriangle<float>.
std::string fieldName(int word) {
  static const char* const kPart[] = {"a0", "dadx", "dady"};
  if (word < 3) return std::string("oow.") + kPart[word];
  if (word == 3) return "originX";
  if (word == 4) return "originY";
  if (word < 32) {
    const int p = (word - 5) / 3;
    return "attr[" + std::to_string(p / 3) + "][" + std::to_string(p % 3) + "]." +
           kPart[(word - 5) % 3];
  }
  if (word < 35) return "flat[" + std::to_string(word - 32) + "]";
  return word == 35 ? "object" : "primitive";
}

// "" where a and b hold the same bytes, else the first float that differs, in hex. With
// anyNaN, two NaNs count as the same.
std::string difference(const Shade& a, const Shade& b, bool anyNaN = false) {
  std::uint32_t wa[37], wb[37];
  std::memcpy(wa, &a, sizeof wa);
  std::memcpy(wb, &b, sizeof wb);
  for (int w = 0; w < 37; ++w) {
    if (wa[w] == wb[w] || (anyNaN && std::isnan(fromBits(wa[w])) && std::isnan(fromBits(wb[w]))))
      continue;
    char text[96];
    std::snprintf(text, sizeof text, "%s: lanes %08x, scalar %08x", fieldName(w).c_str(),
                  static_cast<unsigned>(wa[w]), static_cast<unsigned>(wb[w]));
    return text;
  }
  return "";
}

class Generator {
 public:
  Generator(std::uint64_t seed, bool anyPayload) : rng_(seed), anyPayload_(anyPayload) {}

  float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng_); }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  bool chance(int percent) { return pick(100) < percent; }
  std::uint32_t bits() { return static_cast<std::uint32_t>(rng_()); }
  float sign() { return chance(50) ? 1.0f : -1.0f; }

  // With anyPayload, a NaN of random sign and payload, signalling or quiet; else the one
  // NaN that x86 arithmetic itself makes.
  float nan() {
    if (!anyPayload_) return fromBits(kDefaultNaN);
    std::uint32_t mantissa = bits() & 0x7FFFFF;
    if (mantissa == 0) mantissa = 1;
    return fromBits((bits() & 0x80000000u) | 0x7F800000u | mantissa);
  }
  // Random bits, a NaN among them as nan() makes it.
  float anyFloat() {
    const float f = fromBits(bits());
    return std::isnan(f) && !anyPayload_ ? fromBits(kDefaultNaN) : f;
  }
  float nonFinite() { return chance(50) ? nan() : sign() * std::numeric_limits<float>::infinity(); }
  float denormal() {
    std::uint32_t mantissa = bits() & 0x7FFFFF;
    if (mantissa == 0) mantissa = 1;
    return fromBits((bits() & 0x80000000u) | mantissa);
  }

  // Window positions x[k], y[k] of one triangle.
  void triangle(float (&x)[3], float (&y)[3]) {
    switch (pick(16)) {
      case 0:  // coincident: all three, or two of them
      case 1: {
        normal(x, y);
        const int a = pick(3), b = chance(30) ? -1 : (a + 1 + pick(2)) % 3;
        for (int k = 0; k < 3; ++k)
          if (k != a && (b < 0 || k == b)) {
            x[k] = x[a];
            y[k] = y[a];
          }
        break;
      }
      case 2:  // exactly collinear (the products are exact), horizontal or vertical at times
      case 3: {
        const float bx = std::floor(uniform(-50.0f, 2000.0f)) + 0.5f * pick(2);
        const float by = std::floor(uniform(-50.0f, 1100.0f)) + 0.5f * pick(2);
        const float dx = chance(20) ? 0.0f : static_cast<float>(pick(41) - 20);
        const float dy = chance(20) ? 0.0f : static_cast<float>(pick(41) - 20);
        for (int k = 0; k < 3; ++k) {
          const float t = static_cast<float>(pick(9) - 4);
          x[k] = bx + t * dx;
          y[k] = by + t * dy;
        }
        break;
      }
      case 4:  // slivers: nearly collinear, 1/area large
        normal(x, y);
        x[2] = x[0] + (x[1] - x[0]) * 0.5f + uniform(-1e-3f, 1e-3f);
        y[2] = y[0] + (y[1] - y[0]) * 0.5f + uniform(-1e-3f, 1e-3f);
        break;
      case 5:  // huge: products overflow (area inf, or inf - inf)
        for (int k = 0; k < 3; ++k) {
          x[k] = sign() * std::ldexp(uniform(1.0f, 2.0f), 60 + pick(68));
          y[k] = sign() * std::ldexp(uniform(1.0f, 2.0f), 60 + pick(68));
        }
        break;
      case 6:  // tiny: products underflow (area denormal or 0)
        for (int k = 0; k < 3; ++k) {
          x[k] = chance(10) ? denormal() : sign() * std::ldexp(uniform(1.0f, 2.0f), -75 - pick(60));
          y[k] = chance(10) ? denormal() : sign() * std::ldexp(uniform(1.0f, 2.0f), -75 - pick(60));
        }
        break;
      case 7: {  // an ordinary shape scaled by 2^e: finite, far from 1
        normal(x, y);
        const int e = pick(121) - 60;
        for (int k = 0; k < 3; ++k) {
          x[k] = std::ldexp(x[k], e);
          y[k] = std::ldexp(y[k], e);
        }
        break;
      }
      case 8:  // random bits or not finite
        for (int k = 0; k < 3; ++k) {
          x[k] = chance(50) ? anyFloat() : chance(30) ? nonFinite() : uniform(-10.0f, 2000.0f);
          y[k] = chance(50) ? anyFloat() : chance(30) ? nonFinite() : uniform(-10.0f, 1100.0f);
        }
        break;
      default:
        normal(x, y);
        break;
    }
  }

  float oow() {
    const int kind = pick(100);
    if (kind < 35) return 1.0f;
    if (kind < 37) return anyFloat();
    if (kind < 38) return nonFinite();
    if (kind < 40) return chance(50) ? 0.0f : denormal();
    return uniform(1e-4f, 4.0f);
  }

  // One varying component at the three vertices.
  void values(float (&v)[3]) {
    if (chance(15)) {  // constant: every difference 0
      v[0] = v[1] = v[2] = value();
      return;
    }
    for (float& f : v) f = value();
    if (chance(10)) v[pick(3)] = v[pick(3)];
  }

 private:
  float value() {
    switch (pick(20)) {
      case 0:
        return 0.0f;
      case 1:
        return -0.0f;
      case 2:
        return denormal();
      case 3:
        return sign() * std::ldexp(uniform(1.0f, 2.0f), 100 + pick(28));  // large
      case 4:
        return nan();
      case 5:
        return sign() * std::numeric_limits<float>::infinity();
      case 6:
        return anyFloat();
      case 7:
        return uniform(-1.0f, 1.0f);
      case 8:
        return static_cast<float>(pick(5) - 2);
      default:
        return uniform(-1000.0f, 1000.0f);
    }
  }

  void normal(float (&x)[3], float (&y)[3]) {
    const float cx = uniform(-100.0f, 2100.0f), cy = uniform(-100.0f, 1200.0f);
    const float spread = chance(50) ? uniform(0.5f, 4.0f) : uniform(4.0f, 600.0f);
    for (int k = 0; k < 3; ++k) {
      x[k] = cx + uniform(-spread, spread);
      y[k] = cy + uniform(-spread, spread);
      if (chance(20)) {  // pixel centres and half pixels
        x[k] = std::round(x[k] * 2.0f) * 0.5f;
        y[k] = std::round(y[k] * 2.0f) * 0.5f;
      }
    }
  }

  std::mt19937_64 rng_;
  bool anyPayload_;
};

// What the inputs reached, per lane below count.
struct Tally {
  long batchesOf[2][2] = {};  // [phong][relative]
  long lanes = 0, mismatches = 0, payloadsDiffer = 0;
  long ooaInf = 0, ooaNaN = 0, ooaZero = 0, ooaHuge = 0;  // huge: above 2^64, finite
  long nonFiniteCoordinate = 0, hugeCoordinate = 0, tinyCoordinate = 0;
  long oowOne = 0, oowNonFinite = 0;
  long valueNaN = 0, valueInf = 0, valueDenormal = 0, valueNegativeZero = 0, valueLarge = 0;
  long outNaN = 0, outInf = 0, outNegativeZero = 0, outDenormal = 0;  // non-degenerate lanes
};

void tallyLane(const PlaneInputs8& in, int i, int varyings, const Shade& ref, Tally& t) {
  ++t.lanes;
  // PlaneSetup's ooa, for the tally only.
  const float dx01 = in.x[0][i] - in.x[1][i], dy01 = in.y[0][i] - in.y[1][i];
  const float dx20 = in.x[2][i] - in.x[0][i], dy20 = in.y[2][i] - in.y[0][i];
  const float ooa = 1.0f / (dx01 * dy20 - dy01 * dx20);
  t.ooaInf += std::isinf(ooa);
  t.ooaNaN += std::isnan(ooa);
  t.ooaZero += ooa == 0.0f;
  t.ooaHuge += std::isfinite(ooa) && std::fabs(ooa) > 0x1p64f;
  bool nonFinite = false, huge = false, tiny = false;
  for (int k = 0; k < 3; ++k)
    for (const float c : {in.x[k][i], in.y[k][i]}) {
      nonFinite |= !std::isfinite(c);
      huge |= std::isfinite(c) && std::fabs(c) > 1e18f;
      tiny |= c != 0.0f && std::fabs(c) < 1e-20f;
    }
  t.nonFiniteCoordinate += nonFinite;
  t.hugeCoordinate += huge;
  t.tinyCoordinate += tiny;
  for (int k = 0; k < 3; ++k) {
    t.oowOne += in.oow[k][i] == 1.0f;
    t.oowNonFinite += !std::isfinite(in.oow[k][i]);
  }
  for (int a = 0; a < varyings; ++a)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) {
        const float v = in.value[a][c][k][i];
        t.valueNaN += std::isnan(v);
        t.valueInf += std::isinf(v);
        t.valueDenormal += std::fpclassify(v) == FP_SUBNORMAL;
        t.valueNegativeZero += bitsOf(v) == 0x80000000u;
        t.valueLarge += std::isfinite(v) && std::fabs(v) > 1e30f;
      }
  if (!std::isfinite(ooa)) return;
  const float* planes = &ref.oow.a0;
  for (int w = 0; w < 3; ++w) {
    const float f = planes[w];
    t.outNaN += std::isnan(f);
    t.outInf += std::isinf(f);
    t.outNegativeZero += bitsOf(f) == 0x80000000u;
    t.outDenormal += std::fpclassify(f) == FP_SUBNORMAL;
  }
  for (int a = 0; a < varyings; ++a)
    for (int c = 0; c < 3; ++c)
      for (const float f : {ref.attr[a][c].a0, ref.attr[a][c].dadx, ref.attr[a][c].dady}) {
        t.outNaN += std::isnan(f);
        t.outInf += std::isinf(f);
        t.outNegativeZero += bitsOf(f) == 0x80000000u;
        t.outDenormal += std::fpclassify(f) == FP_SUBNORMAL;
      }
}

// Random bits in every input of lanes count..7: computed and discarded.
void fillUnusedLanes(PlaneInputs8& in, int count, Generator& gen) {
  for (int i = count; i < 8; ++i)
    for (int k = 0; k < 3; ++k) {
      in.x[k][i] = fromBits(gen.bits());
      in.y[k][i] = fromBits(gen.bits());
      in.oow[k][i] = fromBits(gen.bits());
      for (auto& varying : in.value)
        for (auto& component : varying) component[k][i] = fromBits(gen.bits());
    }
}

// Lanes 0..count-1 against the reference, the triangles at and past count against the
// sentinel. out[8] is one past the largest batch. With anyNaN, two NaNs count as the same
// (payloadsDiffer counts the floats where they were not).
void compareBatch(const PlaneInputs8& in, int count, int varyings, bool relative, bool anyNaN,
                  Tally& t) {
  Shade lanes[9], scalar[9];
  std::memset(lanes, kSentinel, sizeof lanes);
  std::memset(scalar, kSentinel, sizeof scalar);
  planes8Avx2(in, count, varyings, relative, lanes);
  for (int i = 0; i < count; ++i) {
    referencePlanes(in, i, varyings, relative, scalar[i]);
    tallyLane(in, i, varyings, scalar[i], t);
  }
  for (int i = 0; i < 9; ++i) {
    const std::string diff = difference(lanes[i], scalar[i], anyNaN);
    if (!diff.empty() && ++t.mismatches <= 10)
      ADD_FAILURE() << "lane " << i << " of " << count << ", varyings " << varyings
                    << (relative ? ", relative" : ", llvmpipe") << ": " << diff << " (x "
                    << in.x[0][i % 8] << " " << in.x[1][i % 8] << " " << in.x[2][i % 8] << ", y "
                    << in.y[0][i % 8] << " " << in.y[1][i % 8] << " " << in.y[2][i % 8] << ")";
    if (diff.empty() && !difference(lanes[i], scalar[i]).empty()) ++t.payloadsDiffer;
  }
}

// `batches` random batches of 1 to 8 lanes, plane kinds and shading modes mixed.
Tally compareRandomBatches(std::uint64_t seed, bool anyPayload, int batches) {
  Generator gen(seed, anyPayload);
  Tally tally;
  for (int batch = 0; batch < batches; ++batch) {
    const int count = gen.chance(70) ? 8 : 1 + gen.pick(8);
    const int varyings = gen.chance(50) ? kPhongVaryings : kGouraudVaryings;
    const bool relative = gen.chance(50);
    ++tally.batchesOf[varyings == kPhongVaryings][relative];
    PlaneInputs8 in;
    for (int i = 0; i < count; ++i) {
      float x[3], y[3];
      gen.triangle(x, y);
      for (int k = 0; k < 3; ++k) {
        in.x[k][i] = x[k];
        in.y[k][i] = y[k];
      }
      const bool affine = gen.chance(30);
      for (int k = 0; k < 3; ++k) in.oow[k][i] = affine ? 1.0f : gen.oow();
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) {
          float v[3];
          gen.values(v);
          for (int k = 0; k < 3; ++k) in.value[a][c][k][i] = v[k];
        }
    }
    fillUnusedLanes(in, count, gen);
    compareBatch(in, count, varyings, relative, anyPayload, tally);
  }
  return tally;
}

void expectReached(const Tally& tally) {
  for (const auto& byRelative : tally.batchesOf)
    for (const long n : byRelative) EXPECT_GT(n, 40'000);
  // What the inputs reached (of ~1.4M lanes).
  EXPECT_GT(tally.lanes, 1'000'000);
  EXPECT_GT(tally.ooaInf, 100'000);  // coincident, collinear, underflowed
  EXPECT_GT(tally.ooaNaN, 20'000);   // inf - inf, NaN coordinates
  EXPECT_GT(tally.ooaZero, 10'000);  // area overflowed to inf: a finite ooa of 0
  EXPECT_GT(tally.ooaHuge, 10'000);
  EXPECT_GT(tally.nonFiniteCoordinate, 10'000);
  EXPECT_GT(tally.hugeCoordinate, 50'000);
  EXPECT_GT(tally.tinyCoordinate, 50'000);
  EXPECT_GT(tally.oowOne, 500'000);
  EXPECT_GT(tally.oowNonFinite, 10'000);
  EXPECT_GT(tally.valueNaN, 100'000);
  EXPECT_GT(tally.valueInf, 100'000);
  EXPECT_GT(tally.valueDenormal, 100'000);
  EXPECT_GT(tally.valueNegativeZero, 100'000);
  EXPECT_GT(tally.valueLarge, 100'000);
  EXPECT_GT(tally.outNaN, 100'000);
  EXPECT_GT(tally.outInf, 10'000);
  EXPECT_GT(tally.outNegativeZero, 100'000);
  EXPECT_GT(tally.outDenormal, 1'000);
  std::printf(
      "lanes %ld; ooa inf %ld NaN %ld 0 %ld huge %ld; coordinates non-finite %ld huge %ld tiny "
      "%ld; values NaN %ld inf %ld denormal %ld -0 %ld large %ld; non-degenerate planes' NaN %ld "
      "inf %ld -0 %ld denormal %ld; triangles with NaN payloads that differ %ld\n",
      tally.lanes, tally.ooaInf, tally.ooaNaN, tally.ooaZero, tally.ooaHuge,
      tally.nonFiniteCoordinate, tally.hugeCoordinate, tally.tinyCoordinate, tally.valueNaN,
      tally.valueInf, tally.valueDenormal, tally.valueNegativeZero, tally.valueLarge, tally.outNaN,
      tally.outInf, tally.outNegativeZero, tally.outDenormal, tally.payloadsDiffer);
}

// Every NaN of the inputs the default NaN, as every NaN the arithmetic makes: then the
// result does not depend on the order of a commutative operation's operands either, and
// every byte must match.
TEST(PlaneSetupAvx2, MatchesScalarPlaneSetupBitForBit) {
  if (!avx2Supported()) GTEST_SKIP() << "no AVX2 on this CPU";
  const Tally tally = compareRandomBatches(20261218, false, 200'000);
  EXPECT_EQ(tally.mismatches, 0);
  EXPECT_EQ(tally.payloadsDiffer, 0);
  expectReached(tally);
}

// NaNs of any payload in the inputs: where two different ones meet in a + or *, the one
// that propagates is the first operand's, and GCC orders those operands as it likes (the
// scalar reference compiled here computes oow * value and dy20o * da01 for the source's
// value * oow and da01 * dy20o), so no fixed order of the lanes' operands matches every
// compilation of the scalar code. Every other byte must match, and a NaN be a NaN.
TEST(PlaneSetupAvx2, MatchesScalarPlaneSetupUpToNaNPayloadsWithAnyNaNInputs) {
  if (!avx2Supported()) GTEST_SKIP() << "no AVX2 on this CPU";
  const Tally tally = compareRandomBatches(77, true, 200'000);
  EXPECT_EQ(tally.mismatches, 0);
  expectReached(tally);
}

// Worked values: a right triangle with 1/w 1, a collinear one (the constant plane, +0
// gradients even where the value would give -0), and count 0 writing nothing.
TEST(PlaneSetupAvx2, WorkedPlanesAndDegenerateLanes) {
  if (!avx2Supported()) GTEST_SKIP() << "no AVX2 on this CPU";
  PlaneInputs8 in;
  for (int i = 0; i < 8; ++i) {
    // Vertices (10, 20), (14, 20), (10, 28) on even lanes; collinear on odd lanes.
    const float xs[3] = {10.0f, 14.0f, i % 2 ? 18.0f : 10.0f};
    const float ys[3] = {20.0f, 20.0f, i % 2 ? 20.0f : 28.0f};
    for (int k = 0; k < 3; ++k) {
      in.x[k][i] = xs[k];
      in.y[k][i] = ys[k];
      in.oow[k][i] = 1.0f;
      // Value 1 + 2x + 3y at each vertex (negated on the colour's blue).
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c)
          in.value[a][c][k][i] = (c == 2 ? -1.0f : 1.0f) * (1.0f + 2.0f * xs[k] + 3.0f * ys[k]);
    }
  }
  Shade out[8];
  std::memset(out, kSentinel, sizeof out);
  planes8Avx2(in, 0, kPhongVaryings, true, out);
  for (const Shade& s : out) {
    unsigned char bytes[sizeof(Shade)];
    std::memcpy(bytes, &s, sizeof bytes);
    for (const unsigned char b : bytes) ASSERT_EQ(b, kSentinel);
  }
  planes8Avx2(in, 8, kPhongVaryings, false, out);
  // llvmpipe: a0 at pixel (0, 0), whose sample is (0.5, 0.5): 1 + 1 + 1.5 = 3.5.
  EXPECT_EQ(out[0].attr[0][0].a0, 3.5f);
  EXPECT_EQ(out[0].attr[0][0].dadx, 2.0f);
  EXPECT_EQ(out[0].attr[0][0].dady, 3.0f);
  EXPECT_EQ(out[0].attr[2][2].dadx, -2.0f);
  EXPECT_EQ(bitsOf(out[0].oow.dadx), 0u);  // 1 - 1 = +0 at every vertex
  EXPECT_EQ(bitsOf(out[0].originX), 0u);
  // Collinear: {a0, +0, +0}; the blue's gradients would otherwise be NaN.
  EXPECT_EQ(out[1].attr[2][2].a0, -(1.0f + 20.0f + 60.0f));
  EXPECT_EQ(bitsOf(out[1].attr[2][2].dadx), 0u);
  EXPECT_EQ(bitsOf(out[1].attr[2][2].dady), 0u);
  planes8Avx2(in, 8, kPhongVaryings, true, out);
  // Relative: a0 at vertex 0, origin (9.5, 19.5).
  EXPECT_EQ(out[0].attr[1][1].a0, 1.0f + 20.0f + 60.0f);
  EXPECT_EQ(out[0].originX, 9.5f);
  EXPECT_EQ(out[0].originY, 19.5f);
  // Pixel (14, 20), sampled at (14.5, 20.5).
  EXPECT_EQ(out[0].attr[1][1].at(14.0f - 9.5f, 20.0f - 19.5f), 1.0f + 29.0f + 61.5f);
}

// Memory whose last byte is followed by an inaccessible page: a read past `bytes` faults.
class GuardedBuffer {
 public:
  explicit GuardedBuffer(std::size_t bytes) {
    const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    size_ = (bytes + page - 1) / page * page + page;
    void* p = mmap(nullptr, size_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    base_ = p == MAP_FAILED ? nullptr : static_cast<unsigned char*>(p);
    if (base_ && mprotect(base_ + size_ - page, page, PROT_NONE) != 0) {
      munmap(base_, size_);
      base_ = nullptr;
    }
    end_ = base_ ? base_ + size_ - page : nullptr;
  }
  ~GuardedBuffer() {
    if (base_) munmap(base_, size_);
  }
  GuardedBuffer(const GuardedBuffer&) = delete;
  GuardedBuffer& operator=(const GuardedBuffer&) = delete;
  // n objects of T ending where the accessible memory ends.
  template <typename T>
  T* last(std::size_t n) const {
    return end_ ? reinterpret_cast<T*>(end_ - n * sizeof(T)) : nullptr;
  }

 private:
  unsigned char* base_ = nullptr;
  unsigned char* end_ = nullptr;
  std::size_t size_ = 0;
};

// The packing against the fields read one by one: every row bit for bit, lanes at and past
// count lane 0's, value rows at and past varyings not written, and no byte read past a
// varying (the arrays end at an inaccessible page, and their last elements are often used;
// the pointers of lanes at and past count are null).
TEST(PlaneSetupAvx2, PacksTheInputsOfTheSetUpVertices) {
  if (!avx2Supported()) GTEST_SKIP() << "no AVX2 on this CPU";
  constexpr std::size_t kVertices = 64;
  GuardedBuffer screenMemory(kVertices * sizeof(ScreenVertex<float>));
  GuardedBuffer attrMemory(kVertices * sizeof(scene::Vec3<float>));
  ScreenVertex<float>* screens = screenMemory.last<ScreenVertex<float>>(kVertices);
  scene::Vec3<float>* attrs = attrMemory.last<scene::Vec3<float>>(kVertices);
  ASSERT_NE(screens, nullptr);
  ASSERT_NE(attrs, nullptr);
  Generator gen(11, true);
  long lastUsed = 0, batches = 0;
  for (int batch = 0; batch < 20'000; ++batch) {
    for (std::size_t j = 0; j < kVertices; ++j) {
      screens[j] = {{gen.anyFloat(), gen.anyFloat(), gen.anyFloat()}, gen.anyFloat()};
      attrs[j] = {gen.anyFloat(), gen.anyFloat(), gen.anyFloat()};
    }
    const int count = 1 + gen.pick(8);
    const int varyings = gen.chance(50) ? kPhongVaryings : kGouraudVaryings;
    const bool perspective = gen.chance(50);
    auto index = [&] {
      return gen.chance(20) ? kVertices - 1 : static_cast<std::size_t>(gen.pick(64));
    };
    const ScreenVertex<float>* screen[3][8] = {};
    const scene::Vec3<float>* attr[3][3][8] = {};
    for (int i = 0; i < count; ++i)
      for (int k = 0; k < 3; ++k) {
        const std::size_t j = index();
        lastUsed += j == kVertices - 1;
        screen[k][i] = screens + j;
        for (int a = 0; a < varyings; ++a) attr[a][k][i] = attrs + index();
      }
    PlaneInputs8 expected, packed;
    std::memset(&expected, kSentinel, sizeof expected);
    std::memset(&packed, kSentinel, sizeof packed);
    for (int i = 0; i < 8; ++i) {
      const int from = i < count ? i : 0;
      for (int k = 0; k < 3; ++k) {
        expected.x[k][i] = screen[k][from]->x();
        expected.y[k][i] = screen[k][from]->y();
        expected.oow[k][i] = perspective ? screen[k][from]->iw : 1.0f;
        for (int a = 0; a < varyings; ++a)
          for (int c = 0; c < 3; ++c) expected.value[a][c][k][i] = (*attr[a][k][from])[c];
      }
    }
    packPlaneInputs8Avx2(screen, attr, count, varyings, perspective, packed);
    ++batches;
    ASSERT_EQ(std::memcmp(&expected, &packed, sizeof expected), 0)
        << "batch " << batch << ": count " << count << ", varyings " << varyings
        << (perspective ? ", perspective" : ", affine");
  }
  EXPECT_EQ(batches, 20'000);
  EXPECT_GT(lastUsed, 10'000);  // the element next to the inaccessible page
}

}  // namespace
}  // namespace phongdiff::software
