// The illumination model against values worked out by hand, in float and in double:
// each case pins one rule of docs/scene.md's model (the N.L gate, x^0 = 1, the zero
// normal, attenuation, clamping, a light on the surface), independently of the code.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "phongdiff/scene/PhongModel.hpp"

namespace phongdiff::scene {
namespace {

template <typename T>
class PhongModelTest : public ::testing::Test {
 protected:
  using V = Vec3<T>;
  // ka * Ia = `ambient`; one white light at `light`; no attenuation unless given.
  static PhongTerms<T> terms(V ambient, V kd, V ks, T n, std::vector<PhongLight<T>> lights) {
    PhongTerms<T> t;
    t.ambient = ambient;
    t.kd = kd;
    t.ks = ks;
    t.n = n;
    t.useAmbient = ambient != V(0);
    t.useDiffuse = kd != V(0) && !lights.empty();
    t.useSpecular = ks != V(0) && !lights.empty();
    t.lights = std::move(lights);
    return t;
  }
  static PhongLight<T> white(V position, V attenuation = V(1, 0, 0)) {
    return {position, V(1), attenuation};
  }
  // float carries about 7 digits; the hand values are exact decimals or simple fractions.
  static constexpr double kTol = sizeof(T) == 4 ? 2e-7 : 1e-15;
  static void expectNear(V got, double r, double g, double b) {
    EXPECT_NEAR(got.r, r, kTol);
    EXPECT_NEAR(got.g, g, kTol);
    EXPECT_NEAR(got.b, b, kTol);
  }
};

using Precisions = ::testing::Types<float, double>;
TYPED_TEST_SUITE(PhongModelTest, Precisions);

TYPED_TEST(PhongModelTest, HeadOnLightGivesAmbientPlusDiffusePlusSpecular) {
  using V = Vec3<TypeParam>;
  // L = N = R = V = +z: N.L = 1, R.V = 1, so I = 0.05 + 0.5 + 0.25 = 0.8.
  const auto t = this->terms(V(0.05), V(0.5), V(0.25), 2, {this->white(V(0, 0, 5))});
  this->expectNear(phongShade(t, V(0), V(0, 0, 1), V(1), V(0, 0, 10)), 0.8, 0.8, 0.8);
}

TYPED_TEST(PhongModelTest, ObliqueAttenuatedLightWorkedByHand) {
  using V = Vec3<TypeParam>;
  // Light at (3, 0, 4): d = 5, L = (0.6, 0, 0.8), N.L = 0.8. Eye at (0, 0, 5): V = +z,
  // R = 2 (N.L) N - L = (-0.6, 0, 0.8), R.V = 0.8, (R.V)^3 = 0.512.
  // Attenuation 1 / (1 + 0.1 * 5 + 0.01 * 25) = 1 / 1.75.
  // c = (1, 0.5, 0.25): diffuse 0.5 c 0.8 = (0.4, 0.2, 0.1); specular 0.5 * 0.512 = 0.256;
  // ambient 0.1 c = (0.1, 0.05, 0.025). I = ambient + (diffuse + specular) / 1.75.
  const auto t = this->terms(V(0.1), V(0.5), V(0.5), 3, {this->white(V(3, 0, 4), V(1, 0.1, 0.01))});
  this->expectNear(phongShade(t, V(0), V(0, 0, 1), V(1, 0.5, 0.25), V(0, 0, 5)), 0.1 + 0.656 / 1.75,
                   0.05 + 0.456 / 1.75, 0.025 + 0.356 / 1.75);
}

TYPED_TEST(PhongModelTest, LightBehindTheSurfaceGivesNoSpecularEvenWhenRDotVIsOne) {
  using V = Vec3<TypeParam>;
  // Light at (3, 0, -4): N.L = -0.8, R = (-0.6, 0, -0.8); the eye at (-3, 0, -4) sees
  // R.V = 1, but the specular term is gated by N.L > 0: only the ambient 0.2 is left.
  const auto t = this->terms(V(0.2), V(0.5), V(0.5), 1, {this->white(V(3, 0, -4))});
  this->expectNear(phongShade(t, V(0), V(0, 0, 1), V(1), V(-3, 0, -4)), 0.2, 0.2, 0.2);
}

TYPED_TEST(PhongModelTest, ExponentZeroGivesFullSpecularAtRDotVZero) {
  using V = Vec3<TypeParam>;
  // L = R = +z, eye on the x axis: R.V = 0, and 0^0 = 1 by the model's rule: I = ks = 0.3.
  const auto t = this->terms(V(0), V(0), V(0.3), 0, {this->white(V(0, 0, 5))});
  this->expectNear(phongShade(t, V(0), V(0, 0, 1), V(1), V(5, 0, 0)), 0.3, 0.3, 0.3);
}

TYPED_TEST(PhongModelTest, ZeroNormalIsShadedByAmbientOnly) {
  using V = Vec3<TypeParam>;
  const auto t = this->terms(V(0.25), V(1), V(1), 1, {this->white(V(0, 0, 5))});
  this->expectNear(phongShade(t, V(0), V(0), V(1, 0.5, 0), V(0, 0, 5)), 0.25, 0.125, 0);
}

TYPED_TEST(PhongModelTest, LightOnTheSurfaceContributesNothing) {
  using V = Vec3<TypeParam>;
  // d = 0: no direction; the second light, head on, gives kd = 0.5.
  const auto t = this->terms(V(0), V(0.5), V(0), 1, {this->white(V(0)), this->white(V(0, 0, 2))});
  this->expectNear(phongShade(t, V(0), V(0, 0, 1), V(1), V(0, 0, 5)), 0.5, 0.5, 0.5);
}

TYPED_TEST(PhongModelTest, LightsAddAndTheSumIsClampedToOne) {
  using V = Vec3<TypeParam>;
  // Two head-on lights, each kd 0.4 c: 0.8 c; c = (1, 0.5, 2) gives (0.8, 0.4, 1.6) -> b = 1.
  const auto t =
      this->terms(V(0), V(0.4), V(0), 1, {this->white(V(0, 0, 1)), this->white(V(0, 0, 7))});
  this->expectNear(phongShade(t, V(0), V(0, 0, 1), V(1, 0.5, 2), V(0, 0, 5)), 0.8, 0.4, 1);
}

TYPED_TEST(PhongModelTest, SurfaceSeenFromBehindKeepsItsNormal) {
  using V = Vec3<TypeParam>;
  // The model uses N as given (no two-sided flip): light and eye below a +z normal give
  // ambient only.
  const auto t = this->terms(V(0.1), V(1), V(1), 1, {this->white(V(0, 0, -5))});
  this->expectNear(phongShade(t, V(0), V(0, 0, 1), V(1), V(0, 0, -5)), 0.1, 0.1, 0.1);
}

// The exponents that phongPower evaluates by multiplication (n = 1, 2, integers up to
// kMaxIntegerPower) and one that it leaves to std::pow, on values whose powers are
// exact in binary, or simple decimals.
TYPED_TEST(PhongModelTest, SpecialisedExponentsGiveTheirPowers) {
  using T = TypeParam;
  EXPECT_EQ(phongPower<T>(T(0), T(0)), T(1));  // 0^0 = 1 by the model's rule
  EXPECT_EQ(phongPower<T>(T(0.375), T(1)), T(0.375));
  EXPECT_EQ(phongPower<T>(T(0.75), T(2)), T(0.5625));
  EXPECT_EQ(phongPower<T>(T(0.5), T(3)), T(0.125));
  EXPECT_EQ(phongPower<T>(T(0.5), T(20)), T(1.0 / 1048576.0));
  EXPECT_EQ(phongPower<T>(T(0.75), T(5)), T(243.0 / 1024.0));
  EXPECT_EQ(phongPower<T>(T(1), T(100000)), T(1));  // beyond kMaxIntegerPower: std::pow
  EXPECT_EQ(phongPower<T>(T(0), T(65536)), T(0));
  EXPECT_NEAR(phongPower<T>(T(0.64), T(2.5)), 0.32768, this->kTol);  // 0.8^5
  EXPECT_NEAR(phongPower<T>(T(0.9), T(10)), 0.3486784401, this->kTol * 10);
}

// Float: integer powers multiplied out in double are within half an ulp of x^n (plus
// the double product's n 2^-53, far below), so never worse than powf's 0.82 ulp.
TEST(PhongPower, FloatIntegerPowersAreWithinHalfAnUlp) {
  for (int n : {3, 4, 5, 7, 10, 20, 64, 100, 1000, 65536}) {
    double worst = 0;
    for (int k = 1; k < 2000; ++k) {
      const float x = 1.0f - static_cast<float>(k) / 4000.0f * (1.0f - 1.0f / 1024.0f);
      const float got = phongPower<float>(x, static_cast<float>(n));
      const double exact = std::pow(static_cast<double>(x), n);
      if (exact < std::numeric_limits<float>::min()) continue;  // subnormal results
      const double ulp = std::nextafter(got, 2.0f) - got;
      worst = std::max(worst, std::abs(got - exact) / ulp);
    }
    EXPECT_LE(worst, 0.5 + 1e-6) << "n = " << n;
  }
}

}  // namespace
}  // namespace phongdiff::scene
