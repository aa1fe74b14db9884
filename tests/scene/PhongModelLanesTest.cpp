// The illumination model in eight AVX2 lanes (Float8): each lane a different case worked
// out by hand (the N.L gate, a zero normal, a light on the surface, the eye on the
// surface, clamping), all in one call, so that every per-lane condition goes through
// select(); and every lane must also give the bits of the one-float model. This file is
// compiled with -mavx2 and its tests skip on a CPU without AVX2.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>

#include "phongdiff/scene/Float8.hpp"
#include "phongdiff/scene/PhongModel.hpp"

namespace phongdiff::scene {
namespace {

using V = Vec3<float>;
using Lanes = std::array<V, 8>;

Vec3x8 pack(const Lanes& v) {
  alignas(32) float x[8], y[8], z[8];
  for (int i = 0; i < 8; ++i) {
    x[i] = v[i].x;
    y[i] = v[i].y;
    z[i] = v[i].z;
  }
  return {Float8::load(x), Float8::load(y), Float8::load(z)};
}

Lanes unpack(const Vec3x8& v) {
  alignas(32) float x[8], y[8], z[8];
  v.x.store(x);
  v.y.store(y);
  v.z.store(z);
  Lanes out;
  for (int i = 0; i < 8; ++i) out[i] = V(x[i], y[i], z[i]);
  return out;
}

bool sameBits(const V& a, const V& b) {
  return std::memcmp(&a, &b, sizeof(V)) == 0;
}

bool hasAvx2() {
  return __builtin_cpu_supports("avx2") != 0;
}

// ka Ia = 0.1, kd = ks = 0.5, n = 3, one white light at (3, 0, 4) with attenuation
// 1 / (1 + 0.1 d + 0.01 d^2): at the origin d = 5, L = (0.6, 0, 0.8), factor 1 / 1.75.
PhongTerms<float> obliqueLight(float n) {
  PhongTerms<float> t;
  t.ambient = V(0.1f);
  t.kd = V(0.5f);
  t.ks = V(0.5f);
  t.n = n;
  t.useAmbient = t.useDiffuse = t.useSpecular = true;
  t.lights = {{V(3, 0, 4), V(1), V(1, 0.1f, 0.01f), 0}};
  return t;
}

TEST(PhongModelLanes, EachLaneIsItsOwnHandWorkedCase) {
  if (!hasAvx2()) GTEST_SKIP() << "no AVX2 on this CPU";
  const PhongTerms<float> t = obliqueLight(3);
  const V o(0), up(0, 0, 1), white(1), c(1, 0.5f, 0.25f);
  //                 p        N             c              eye
  const Lanes p{o, o, o, V(3, 0, 4), o, o, o, o};
  const Lanes N{up, V(0), V(0, 0, -1), up, up, up, up, up};
  const Lanes col{c, c, c, c, white, V(4), white, V(0)};
  const Lanes e{V(0, 0, 5), V(0, 0, 5), V(0, 0, 5),  V(0, 0, 5),
                o,          V(0, 0, 5), V(-3, 0, 4), V(0, 0, 5)};
  const Lanes got = unpack(phongShadeLanes<Float8>(t, pack(p), pack(N), pack(col), pack(e)));
  const double f = 1 / 1.75;
  const std::array<std::array<double, 3>, 8> want{{
      // 0: N.L = 0.8, R = (-0.6, 0, 0.8), R.V = 0.8, 0.8^3 = 0.512: diffuse 0.4 c.
      {0.1 + 0.656 * f, 0.05 + 0.456 * f, 0.025 + 0.356 * f},
      {0.1, 0.05, 0.025},  // 1: zero normal: ambient only
      {0.1, 0.05, 0.025},  // 2: light behind (N.L = -0.8): no diffuse, gated specular
      {0.1, 0.05, 0.025},  // 3: the point is the light (d = 0): no contribution
      {0.1 + 0.4 * f, 0.1 + 0.4 * f, 0.1 + 0.4 * f},  // 4: eye on the point: no highlight
      {1, 1, 1},  // 5: c = 4: 0.4 + (1.6 + 0.256) / 1.75 > 1, clamped
      {0.1 + 0.9 * f, 0.1 + 0.9 * f, 0.1 + 0.9 * f},  // 6: V = R: R.V = 1, specular 0.5
      {0.256 * f, 0.256 * f, 0.256 * f},              // 7: black surface: the highlight only
  }};
  for (int i = 0; i < 8; ++i) {
    EXPECT_NEAR(got[i].r, want[i][0], 3e-7) << "lane " << i;
    EXPECT_NEAR(got[i].g, want[i][1], 3e-7) << "lane " << i;
    EXPECT_NEAR(got[i].b, want[i][2], 3e-7) << "lane " << i;
    EXPECT_TRUE(sameBits(got[i], phongShade(t, p[i], N[i], col[i], e[i]))) << "lane " << i;
  }
}

TEST(PhongModelLanes, MistakeRulesGiveTheScalarBitsInEveryLane) {
  if (!hasAvx2()) GTEST_SKIP() << "no AVX2 on this CPU";
  const V o(0), c(0.9f, 0.6f, 0.3f);
  const Lanes p{o, o, V(1, 2, 0), V(-1, 0.5f, 0), o, V(3, 0, 4), o, V(0.2f, 0.1f, 0)};
  const Lanes N{V(0, 0, 1), V(0, 0, -1), V(0.6f, 0, 0.8f), V(0, 0.6f, 0.8f),
                V(0),       V(0, 0, 1),  V(1, 0, 0),       V(0, 0, 1)};
  const Lanes e{V(0, 0, 5), V(0, 0, 5), V(2, 2, 2), V(-3, 0, 4),
                V(0, 0, 5), V(1, 1, 1), o,          V(-5, 1, 2)};
  const Lanes col{c, c, c, c, c, V(3), c, c};
  for (float n : {0.0f, 1.0f, 2.0f, 7.0f, 2.5f}) {
    for (const ModelRules rules :
         {ModelRules{}, ModelRules{false}, ModelRules{true, Specular::HalfVector},
          ModelRules{true, Specular::Reflection, false}}) {
      PhongTerms<float> t = obliqueLight(n);
      t.rules = rules;
      const Lanes got = unpack(phongShadeLanes<Float8>(t, pack(p), pack(N), pack(col), pack(e)));
      for (int i = 0; i < 8; ++i)
        EXPECT_TRUE(sameBits(got[i], phongShade(t, p[i], N[i], col[i], e[i])))
            << "lane " << i << " n " << n << " gate " << rules.specularGate << " specular "
            << int(rules.specular) << " clamp " << rules.clamp;
    }
  }
}

TEST(PhongModelLanes, SafeNormalizeGivesTheScalarBitsInEveryLane) {
  if (!hasAvx2()) GTEST_SKIP() << "no AVX2 on this CPU";
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  // Ordinary, too long (dot overflows), too short (dot underflows), zero, denormal, NaN,
  // infinite: the last five take the one-lane rule.
  const Lanes v{V(3, 0, 4), V(0.1f, 0.2f, -0.3f), V(3e19f, 4e19f, 0), V(3e-25f, 4e-25f, 0),
                V(0),       V(1e-40f, 0, 0),      V(nan, 1, 0),       V(inf, 1, 0)};
  const Lanes got = unpack(safeNormalizeLanes<Float8>(pack(v)));
  for (int i = 0; i < 8; ++i) EXPECT_TRUE(sameBits(got[i], safeNormalize(v[i]))) << "lane " << i;
  EXPECT_NEAR(got[2].x, 0.6f, 1e-7f);
  EXPECT_NEAR(got[3].y, 0.8f, 1e-7f);
}

TEST(PhongModelLanes, PowerGivesTheScalarBitsInEveryLane) {
  if (!hasAvx2()) GTEST_SKIP() << "no AVX2 on this CPU";
  alignas(32) float x[8] = {0.0f, 1e-3f, 0.25f, 0.5f, 0.7071f, 0.9f, 0.999f, 1.0f};
  for (float n : {0.0f, 1.0f, 2.0f, 3.0f, 20.0f, 100.0f, 65536.0f, 2.5f, 100000.0f}) {
    alignas(32) float got[8];
    phongPower<Float8>(Float8::load(x), n).store(got);
    for (int i = 0; i < 8; ++i)
      EXPECT_EQ(got[i], phongPower<float>(x[i], n)) << "x " << x[i] << " n " << n;
  }
}

}  // namespace
}  // namespace phongdiff::scene
