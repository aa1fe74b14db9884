// The eight-lane triangle setup against setupTriangle, lane by lane and field by field (float
// fields by their bits, a NaN as any NaN: see sameFloat): random triangles of every awkward kind
// (1-3 px, large, slivers, zero area, clockwise, boxes off the framebuffer, snapping ties,
// horizontal edges, depth planes that overflow, coordinates at and past the edge of the lanes'
// exact range, NaN and inf), in batches of 1 to 8 lanes on framebuffers of several sizes. Each test
// also counts that its inputs reached the cases it is there for.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "TriangleSetup.hpp"
#include "TriangleSetupAvx2.hpp"
#include "phongdiff/software/SimdKernel.hpp"

namespace phongdiff::software {
namespace {

using Triangle = std::array<WindowVertex, 3>;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();
// (v - 0.5) * 256 = 2^30 here: the first snapped value past the lanes' exact range
// [-2^30, 2^30 - 1]; -kRangeEdge + 1 snaps to -2^30, the last value inside it.
constexpr float kRangeEdge = 4194304.5f;

// Whether setupTriangle's integer arithmetic is defined for v (no signed overflow: its
// int32 differences and its int64 products and sums); only such triangles are compared,
// since beyond that the reference itself has no defined result.
// a * b - c * d without int64 overflow, into *result.
bool productDifferenceFits(std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t d,
                           std::int64_t* result = nullptr) {
  std::int64_t p, q, r;
  if (__builtin_mul_overflow(a, b, &p) || __builtin_mul_overflow(c, d, &q) ||
      __builtin_sub_overflow(p, q, &r))
    return false;
  if (result) *result = r;
  return true;
}

bool scalarDefined(const Triangle& v) {
  std::int64_t s[2][3];
  for (int k = 0; k < 3; ++k) {
    s[0][k] = snapToFixed(v[k].x);
    s[1][k] = snapToFixed(v[k].y);
  }
  auto fits32 = [](std::int64_t d) {
    return d >= std::numeric_limits<std::int32_t>::min() &&
           d <= std::numeric_limits<std::int32_t>::max();
  };
  for (const auto& c : s) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (!fits32(c[i] - c[j])) return false;
    // maxXf - 1 and maxYf - 1 (+ adj, 0 or 1, after the - 1).
    if (c[0] == std::numeric_limits<std::int32_t>::min() &&
        c[1] == std::numeric_limits<std::int32_t>::min() &&
        c[2] == std::numeric_limits<std::int32_t>::min())
      return false;
  }
  // Edge c of every ordered pair (either setup order), and the signed area and its negation.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!productDifferenceFits(s[1][i] - s[1][j], s[0][i], s[0][i] - s[0][j], s[1][i]))
        return false;
  std::int64_t area = 0;
  return productDifferenceFits(s[0][0] - s[0][1], s[1][2] - s[1][0], s[0][2] - s[0][0],
                               s[1][0] - s[1][1], &area) &&
         area != std::numeric_limits<std::int64_t>::min();
}

// Snapped coordinate of v as a 64-bit value; snapToFixed's int32 wraps beyond int32, so
// the range test asks the float directly.
bool snapsInsideRange(float v) {
  const float scaled = (v - 0.5f) * float(kFixedOne);
  return scaled >= -1073741824.0f && scaled < 1073741824.0f;  // [-2^30, 2^30)
}

bool hasTie(float v) {
  const float scaled = (v - 0.5f) * float(kFixedOne);
  return std::isfinite(scaled) && scaled - std::floor(scaled) == 0.5f;
}

std::string describe(const Triangle& v) {
  std::string s;
  char buf[160];
  for (const WindowVertex& p : v) {
    std::snprintf(buf, sizeof buf, "(%a, %a, %a) ", double(p.x), double(p.y), double(p.z));
    s += buf;
  }
  return s;
}

// The same float bits, or both NaN. Which NaN comes out of an operation on two NaNs (a
// sum of NaN depths in the fallback, say) is not fixed by setupTriangle's source: x86 returns
// the first operand's, and the compiler may order a commutative operation either way (the
// sanitizer build's setupTriangle returns another NaN than this build's for some inputs).
bool sameFloat(float a, float b) {
  return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b) ||
         (std::isnan(a) && std::isnan(b));
}

// Field-by-field identity (float fields by their bits, NaN as NaN); empty when identical.
std::string difference(const RasterTriangle& a, const RasterTriangle& b) {
  std::string d;
  for (int k = 0; k < 3; ++k) {
    const EdgePlane &ea = a.edge[k], &eb = b.edge[k];
    if (ea.c != eb.c || ea.bias != eb.bias || ea.dcdx != eb.dcdx || ea.dcdy != eb.dcdy)
      d += "edge " + std::to_string(k) + " ";
  }
  if (a.area != b.area) d += "area ";
  if (a.minX != b.minX || a.maxX != b.maxX || a.minY != b.minY || a.maxY != b.maxY) d += "box ";
  if (!sameFloat(a.z0, b.z0)) d += "z0 ";
  if (!sameFloat(a.dzdx, b.dzdx)) d += "dzdx ";
  if (!sameFloat(a.dzdy, b.dzdy)) d += "dzdy ";
  if (a.int32Edges != b.int32Edges) d += "int32Edges ";
  return d;
}

// What a run of comparisons reached, for the tests' coverage checks.
struct Tally {
  long lanes = 0, mismatches = 0, accepted = 0, rejectedZeroArea = 0, rejectedBox = 0;
  long swapped = 0, int64Edges = 0, int32Edges = 0, depthFallback = 0, ties = 0;
  long horizontalOwned = 0, horizontalNotOwned = 0;
  long acceptedOutsideRange = 0, acceptedAtRangeEdge = 0, nonFiniteInputs = 0;
};

class Generator {
 public:
  explicit Generator(std::uint64_t seed) : rng_(seed) {}

  float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng_); }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  bool chance(int percent) { return pick(100) < percent; }

  // v, often moved onto a grid where snapping ties or the fill rule decide: pixel centres
  // (k + 0.5: snapped exactly, sample on edges), half pixels, 1/256 (snapped exactly) and
  // odd multiples of 1/512 (ties of the round-half-even).
  float onGrid(float v) {
    switch (pick(6)) {
      case 0:
        return std::floor(v) + 0.5f;
      case 1:
        return std::round(v * 2.0f) * 0.5f;
      case 2:
        return std::round(v * 256.0f) / 256.0f;
      case 3:
        return (std::floor(v * 256.0f) + 0.5f) / 256.0f;
      default:
        return v;
    }
  }

  float depth() {
    switch (pick(12)) {
      case 0:
        return 3e38f * (chance(50) ? 1.0f : -1.0f);  // planes that overflow
      case 1:
        return uniform(-2.0f, 2.0f);
      case 2:
        return 0.5f;
      default:
        return uniform(0.0f, 1.0f);
    }
  }

  WindowVertex near(float cx, float cy, float spread) {
    return {onGrid(cx + uniform(-spread, spread)), onGrid(cy + uniform(-spread, spread)), depth()};
  }

  // One triangle of a randomly chosen kind on a width x height framebuffer.
  Triangle triangle(int width, int height) {
    const float w = float(width), h = float(height);
    Triangle t;
    switch (pick(10)) {
      case 0:
      case 1:
      case 2: {  // 1-3 px, as the 1M sphere's, some on the framebuffer's border
        const float cx = uniform(-3.0f, w + 3.0f), cy = uniform(-3.0f, h + 3.0f);
        const float spread = uniform(0.3f, 2.0f);
        for (WindowVertex& p : t) p = near(cx, cy, spread);
        break;
      }
      case 3: {  // sub-pixel: mostly zero snapped area
        const float cx = uniform(0.0f, w), cy = uniform(0.0f, h);
        for (WindowVertex& p : t) p = near(cx, cy, 0.02f);
        break;
      }
      case 4:  // large, reaching off every side
        for (WindowVertex& p : t) p = near(w * 0.5f, h * 0.5f, 1.5f * (w + h));
        break;
      case 5: {  // sliver: the third vertex on or next to the line through the others
        t[0] = near(w * 0.5f, h * 0.5f, w + h);
        t[1] = near(w * 0.5f, h * 0.5f, w + h);
        const float s = uniform(-0.5f, 1.5f), off = chance(30) ? 0.0f : uniform(-0.01f, 0.01f);
        t[2] = {t[0].x + s * (t[1].x - t[0].x) + off, t[0].y + s * (t[1].y - t[0].y) - off,
                depth()};
        break;
      }
      case 6: {  // degenerate: repeated vertices, or an axis-parallel line
        t[0] = near(uniform(0.0f, w), uniform(0.0f, h), 3.0f);
        t[1] = chance(50) ? t[0] : WindowVertex{t[0].x + uniform(-4.0f, 4.0f), t[0].y, depth()};
        t[2] = chance(50) ? t[0] : t[1];
        if (chance(50)) std::swap(t[1], t[pick(3)]);
        break;
      }
      case 7: {  // box off the framebuffer on one side
        float cx = uniform(0.0f, w), cy = uniform(0.0f, h);
        const float away = uniform(2.0f, 40.0f);
        switch (pick(4)) {
          case 0:
            cx = -away;
            break;
          case 1:
            cx = w + away;
            break;
          case 2:
            cy = -away;
            break;
          default:
            cy = h + away;
            break;
        }
        for (WindowVertex& p : t) p = near(cx, cy, 1.5f);
        break;
      }
      case 8:  // axis-aligned right triangles: horizontal and vertical edges on pixel lines
      {
        const float x0 = std::round(uniform(-2.0f, w + 2.0f)) + (chance(50) ? 0.5f : 0.0f);
        const float y0 = std::round(uniform(-2.0f, h + 2.0f)) + (chance(50) ? 0.5f : 0.0f);
        const float dx = std::round(uniform(-6.0f, 6.0f)) * 0.5f;
        const float dy = std::round(uniform(-6.0f, 6.0f)) * 0.5f;
        t = {{{x0, y0, depth()}, {x0 + dx, y0, depth()}, {x0, y0 + dy, depth()}}};
        break;
      }
      default:  // huge extents: the int64 edge path, near-overflow float areas
        for (WindowVertex& p : t) p = near(w * 0.5f, h * 0.5f, uniform(1e4f, 3e6f));
        break;
    }
    return t;
  }

  // One coordinate at the edge of the lanes' exact range or past it.
  float farCoordinate() {
    const float sign = chance(50) ? 1.0f : -1.0f;
    switch (pick(5)) {
      case 0:  // both sides of the edge (the float step here is 0.5)
        return sign > 0 ? kRangeEdge + 0.5f * float(pick(9) - 4)
                        : -kRangeEdge + 1.0f + 0.5f * float(pick(9) - 4);
      case 1:
        return sign * uniform(kRangeEdge, 8.3e6f);  // past it, inside int32
      case 2:
        return sign * uniform(8.4e6f, 1e9f);  // past int32
      case 3:
        return sign * 3e38f;
      default: {
        const float special[] = {kNaN, kInf, -kInf, -kNaN};
        return special[pick(4)];
      }
    }
  }

  // A small or large triangle on the framebuffer with one or two coordinates (x, y or z)
  // replaced by farCoordinate().
  Triangle farTriangle(int width, int height) {
    Triangle t;
    const float cx = uniform(0.0f, float(width)), cy = uniform(0.0f, float(height));
    const float spread = chance(50) ? 2.0f : float(width);
    for (WindowVertex& p : t) p = near(cx, cy, spread);
    for (int n = 1 + pick(2); n > 0; --n) {
      WindowVertex& p = t[pick(3)];
      float* field[] = {&p.x, &p.y, &p.z};
      *field[pick(chance(80) ? 2 : 3)] = farCoordinate();
    }
    return t;
  }

  std::mt19937_64& engine() { return rng_; }

 private:
  std::mt19937_64 rng_;
};

// Lanes 0..count-1 of `tris` through setupTriangles8Avx2 and each through setupTriangle;
// counts what it compared into `tally`, reports every mismatch (the first few in detail).
void compareBatch(const Triangle* tris, int count, int width, int height, Tally& tally,
                  std::mt19937_64& rng) {
  WindowTriangles8 in;
  for (int i = 0; i < 8; ++i)
    for (int k = 0; k < 3; ++k) {
      if (i < count) {
        in.x[k][i] = tris[i][k].x;
        in.y[k][i] = tris[i][k].y;
        in.z[k][i] = tris[i][k].z;
      } else {  // ignored lanes: arbitrary bits, NaNs included
        in.x[k][i] = std::bit_cast<float>(static_cast<std::uint32_t>(rng()));
        in.y[k][i] = std::bit_cast<float>(static_cast<std::uint32_t>(rng()));
        in.z[k][i] = kNaN;
      }
    }
  RasterTriangle out[8];
  std::memset(static_cast<void*>(out), 0xA5, sizeof out);
  RasterTriangle untouched;
  std::memset(static_cast<void*>(&untouched), 0xA5, sizeof untouched);
  unsigned swapped = 0xDEADu;
  const unsigned accepted = setupTriangles8Avx2(in, count, width, height, out, &swapped);

  auto fail = [&](const std::string& what) {
    if (++tally.mismatches <= 10) ADD_FAILURE() << what;
  };
  if ((accepted >> count) != 0 || (swapped & ~accepted) != 0)
    fail("bits past count or swapped bits of rejected lanes: accepted " + std::to_string(accepted) +
         " swapped " + std::to_string(swapped));
  for (int i = count; i < 8; ++i)
    if (std::memcmp(&out[i], &untouched, sizeof untouched) != 0)
      fail("lane " + std::to_string(i) + " past count " + std::to_string(count) + " written");

  for (int i = 0; i < count; ++i) {
    const Triangle& v = tris[i];
    ++tally.lanes;
    RasterTriangle ref;
    ref.area = 0;  // written only past the zero-area rejection
    std::array<int, 3> order{};
    const bool ok = setupTriangle(v, width, height, ref, order);
    const bool got = (accepted >> i & 1u) != 0;
    const std::string where = "lane " + std::to_string(i) + " of " + std::to_string(count) +
                              " on " + std::to_string(width) + "x" + std::to_string(height) + ": " +
                              describe(v);
    if (got != ok) {
      fail("accepted " + std::to_string(got) + ", setupTriangle " + std::to_string(ok) + " at " +
           where);
      continue;
    }
    bool inside = true, edge = false, finite = true;
    for (const WindowVertex& p : v) {
      for (float c : {p.x, p.y}) {
        inside = inside && snapsInsideRange(c);
        edge = edge || std::fabs(c) == kRangeEdge || c == -kRangeEdge + 1.0f;
        if (hasTie(c)) ++tally.ties;
      }
      finite = finite && std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    }
    if (!finite) ++tally.nonFiniteInputs;
    if (!ok) {
      if (ref.area == 0)
        ++tally.rejectedZeroArea;
      else
        ++tally.rejectedBox;
      continue;
    }
    ++tally.accepted;
    const bool flipped = order == std::array<int, 3>{1, 0, 2};
    if (!flipped && order != std::array<int, 3>{0, 1, 2}) fail("setupTriangle order? " + where);
    if (((swapped >> i & 1u) != 0) != flipped) fail("swapped bit differs at " + where);
    if (const std::string d = difference(out[i], ref); !d.empty())
      fail("differs in " + d + "at " + where);
    if (flipped) ++tally.swapped;
    if (ref.int32Edges)
      ++tally.int32Edges;
    else
      ++tally.int64Edges;
    if (ref.dzdx == 0.0f && ref.dzdy == 0.0f && !(v[0].z == v[1].z && v[1].z == v[2].z))
      ++tally.depthFallback;
    for (const EdgePlane& e : ref.edge)
      if (e.dcdx == 0) ++(e.bias != 0 ? tally.horizontalOwned : tally.horizontalNotOwned);
    if (!inside) ++tally.acceptedOutsideRange;
    if (edge) ++tally.acceptedAtRangeEdge;
  }
}

constexpr int kSizes[][2] = {{1920, 1080}, {96, 96}, {1, 1}, {7, 3}, {4096, 4096}};

TEST(TriangleSetupAvx2, MatchesScalarSetupBitForBit) {
  if (!avx2Supported()) GTEST_SKIP() << "no AVX2 on this CPU";
  Generator gen(20261218);
  Tally tally;
  long undefined = 0;
  for (int batch = 0; batch < 300'000; ++batch) {
    const auto& size = kSizes[gen.pick(10) < 6 ? 0 : gen.pick(5)];
    const int count = gen.chance(85) ? 8 : 1 + gen.pick(8);
    Triangle tris[8];
    for (int i = 0; i < count; ++i) {
      do {
        tris[i] =
            gen.chance(3) ? gen.farTriangle(size[0], size[1]) : gen.triangle(size[0], size[1]);
      } while (!scalarDefined(tris[i]) && ++undefined);
    }
    compareBatch(tris, count, size[0], size[1], tally, gen.engine());
  }
  EXPECT_EQ(tally.mismatches, 0);
  // What the inputs reached (a few thousand of each at least, of ~2.3M lanes).
  EXPECT_GT(tally.lanes, 2'000'000);
  EXPECT_GT(tally.accepted, 500'000);
  EXPECT_GT(tally.rejectedZeroArea, 50'000);
  EXPECT_GT(tally.rejectedBox, 50'000);
  EXPECT_GT(tally.swapped, 200'000);
  EXPECT_GT(tally.int64Edges, 20'000);
  EXPECT_GT(tally.int32Edges, 200'000);
  EXPECT_GT(tally.depthFallback, 5'000);
  EXPECT_GT(tally.ties, 100'000);
  EXPECT_GT(tally.horizontalOwned, 20'000);
  EXPECT_GT(tally.horizontalNotOwned, 20'000);
  EXPECT_GT(tally.acceptedOutsideRange, 2'000);
  EXPECT_GT(tally.acceptedAtRangeEdge, 100);
  EXPECT_GT(tally.nonFiniteInputs, 2'000);
  std::printf(
      "lanes %ld accepted %ld (outside the lanes' range %ld) zero-area %ld box %ld swapped %ld "
      "int64 %ld depth fallback %ld ties %ld; %ld undefined for setupTriangle, redrawn\n",
      tally.lanes, tally.accepted, tally.acceptedOutsideRange, tally.rejectedZeroArea,
      tally.rejectedBox, tally.swapped, tally.int64Edges, tally.depthFallback, tally.ties,
      undefined);
}

// Every lane a triangle with coordinates at or past the edge of the exact range, or not
// finite: the lanes that go to setupTriangle, next to ones that stay in the vector.
TEST(TriangleSetupAvx2, MatchesScalarAtAndPastTheEdgeOfTheExactRange) {
  if (!avx2Supported()) GTEST_SKIP() << "no AVX2 on this CPU";
  Generator gen(7);
  Tally tally;
  for (int batch = 0; batch < 40'000; ++batch) {
    Triangle tris[8];
    for (Triangle& t : tris) do
        t = gen.farTriangle(1920, 1080);
      while (!scalarDefined(t));
    compareBatch(tris, 8, 1920, 1080, tally, gen.engine());
  }
  EXPECT_EQ(tally.mismatches, 0);
  EXPECT_GT(tally.acceptedOutsideRange, 10'000);
  EXPECT_GT(tally.acceptedAtRangeEdge, 2'000);
  EXPECT_GT(tally.accepted - tally.acceptedOutsideRange, 10'000);
  EXPECT_GT(tally.nonFiniteInputs, 20'000);
}

// Right triangles whose snapped extents X, Y put edgeValuesFitInt32's bound
// B = 2XY + 256 (X + Y) just below INT32_MAX (X the largest that fits for that Y) and just
// above it (X + 1): int32Edges must come out so, in every setup order. No X, Y give a B in
// (INT32_MAX - 5, INT32_MAX]: the largest below is 2^31 - 6 (X = 7405101, Y = 17; a search
// over every Y < 2^23 finds no larger), the smallest above 2^31, and both are reached here.
TEST(TriangleSetupAvx2, DecidesTheInt32EdgeBoundAtItsLimit) {
  if (!avx2Supported()) GTEST_SKIP() << "no AVX2 on this CPU";
  Generator gen(11);
  Tally tally;
  std::int64_t largestFitting = 0, smallestOver = std::numeric_limits<std::int64_t>::max();
  for (std::int64_t ey = 1; ey < 30'000; ++ey) {
    const std::int64_t largest = (std::int64_t{INT32_MAX} - 256 * ey) / (2 * ey + 256);
    for (const std::int64_t ex : {largest, largest + 1}) {
      const std::int64_t bound = 2 * ex * ey + 256 * (ex + ey);
      const bool fits = bound <= INT32_MAX;
      ASSERT_EQ(fits, ex == largest);
      if (fits)
        largestFitting = std::max(largestFitting, bound);
      else
        smallestOver = std::min(smallestOver, bound);
      // Snapped corner (a, b) near pixel 20; v = s / 256 + 0.5 snaps to s exactly.
      const std::int64_t a = 20 * 256 + gen.pick(256), b = 20 * 256 + gen.pick(256);
      auto at = [](std::int64_t sx, std::int64_t sy) {
        return WindowVertex{float(sx) / 256.0f + 0.5f, float(sy) / 256.0f + 0.5f, 0.5f};
      };
      Triangle tris[8];
      for (int i = 0; i < 8; ++i) {
        tris[i] = {{at(a, b), at(a + ex, b), at(a, b + ey)}};
        if (i & 1) std::swap(tris[i][0], tris[i][1]);
        if (i & 2) std::swap(tris[i][0], tris[i][2]);
        if (i & 4) std::swap(tris[i][1], tris[i][2]);
      }
      const long before = tally.int32Edges, accepted = tally.accepted;
      compareBatch(tris, 8, 1 << 20, 1 << 20, tally, gen.engine());
      EXPECT_EQ(tally.accepted - accepted, 8);
      EXPECT_EQ(tally.int32Edges - before, fits ? 8 : 0) << "extents " << ex << " x " << ey;
    }
  }
  EXPECT_EQ(tally.mismatches, 0);
  EXPECT_GT(tally.swapped, 100);
  EXPECT_EQ(largestFitting, (std::int64_t{1} << 31) - 6);
  EXPECT_EQ(smallestOver, std::int64_t{1} << 31);
}

// A triangle past the range in one lane does not disturb its neighbours; count 0 sets up
// nothing.
TEST(TriangleSetupAvx2, SetsUpOnlyTheLanesBelowCount) {
  if (!avx2Supported()) GTEST_SKIP() << "no AVX2 on this CPU";
  const Triangle small{{{10.25f, 10.25f, 0.5f}, {13.0f, 10.5f, 0.25f}, {11.0f, 14.0f, 0.75f}}};
  WindowTriangles8 in;
  for (int i = 0; i < 8; ++i)
    for (int k = 0; k < 3; ++k) {
      in.x[k][i] = small[k].x;
      in.y[k][i] = small[k].y;
      in.z[k][i] = small[k].z;
    }
  // Lane 3: vertices 0 and 1 exchanged (so counter-clockwise), the new vertex 1 far past
  // the range: set up by setupTriangle.
  const Triangle far{{small[1], {-6e6f, small[0].y, small[0].z}, small[2]}};
  for (int k = 0; k < 3; ++k) {
    in.x[k][3] = far[k].x;
    in.y[k][3] = far[k].y;
    in.z[k][3] = far[k].z;
  }
  RasterTriangle out[8];
  unsigned swapped = 0;
  EXPECT_EQ(setupTriangles8Avx2(in, 0, 64, 64, out, &swapped), 0u);
  EXPECT_EQ(swapped, 0u);
  for (int count = 1; count <= 8; ++count) {
    // Into an array of exactly count elements (a write past it shows under ASan).
    std::vector<RasterTriangle> exact(static_cast<std::size_t>(count));
    EXPECT_EQ(setupTriangles8Avx2(in, count, 64, 64, exact.data(), &swapped), (1u << count) - 1u);
  }
  EXPECT_EQ(setupTriangles8Avx2(in, 8, 64, 64, out, &swapped), 0xFFu);
  RasterTriangle ref;
  std::array<int, 3> order;
  ASSERT_TRUE(setupTriangle(small, 64, 64, ref, order));
  ASSERT_EQ(order, (std::array<int, 3>{1, 0, 2}));  // clockwise in fixed point: reordered
  EXPECT_EQ(difference(out[7], ref), "");
  ASSERT_TRUE(setupTriangle(far, 64, 64, ref, order));
  ASSERT_EQ(order, (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(difference(out[3], ref), "");
  EXPECT_EQ(swapped, 0xFFu & ~(1u << 3));
  EXPECT_FALSE(ref.int32Edges);
}

}  // namespace
}  // namespace phongdiff::software
