// The attenuation factor 1 / max(kc + kl d + kq d^2, 1e-20) of scene::phongShade: capped
// at 1e20 so that a denominator that underflows in float (kc = 0, d tiny) cannot make
// the colour inf or NaN; float and double compute the same capped value.
#include <gtest/gtest.h>

#include <cmath>

#include "phongdiff/scene/PhongModel.hpp"

namespace phongdiff::scene {
namespace {

template <typename T>
Vec3<T> shadeAtOrigin(glm::dvec3 lightPosition, double kd) {
  Scene s;
  s.ambient = glm::dvec3(0.5);
  s.lights.push_back({lightPosition, glm::dvec3(1.0), Attenuation{0.0, 0.0, 1e-30}});
  Material m;
  m.ka = glm::dvec3(0.1);
  m.kd = glm::dvec3(kd);
  m.ks = glm::dvec3(0.0);
  const PhongTerms<T> terms = makePhongTerms<T>(m, s, Terms{});
  // Point at the origin, normal +y, white, eye above.
  return phongShade(terms, Vec3<T>(T(0)), Vec3<T>(T(0), T(1), T(0)), Vec3<T>(T(1)),
                    Vec3<T>(T(0), T(5), T(0)));
}

// Light 1e-10 below the surface: kq d^2 = 1e-50 is 0 in float, 1 / 0 = inf, and inf
// times the zero diffuse term (N.L < 0) was NaN. Now: the ambient term alone.
TEST(AttenuationCap, UnderflowingDenominatorBehindTheSurfaceGivesNoNaN) {
  const glm::vec3 f = shadeAtOrigin<float>({0, -1e-10, 0}, 0.7);
  EXPECT_EQ(f, glm::vec3(0.05f));
  EXPECT_EQ(shadeAtOrigin<double>({0, -1e-10, 0}, 0.7), glm::dvec3(0.1 * 0.5));
}

// Light 1e-10 above: the factor is the cap 1e20 in both precisions (uncapped, double
// would give 1e50 and clamp to 1), so kd = 1e-21 adds exactly 0.1.
TEST(AttenuationCap, FactorIsCappedAt1e20InFloatAndDouble) {
  const glm::vec3 f = shadeAtOrigin<float>({0, 1e-10, 0}, 1e-21);
  const glm::dvec3 d = shadeAtOrigin<double>({0, 1e-10, 0}, 1e-21);
  EXPECT_NEAR(d.x, 0.05 + 0.1, 1e-12);
  EXPECT_NEAR(f.x, 0.15f, 1e-6f);
  EXPECT_TRUE(std::isfinite(f.y) && std::isfinite(f.z));
}

}  // namespace
}  // namespace phongdiff::scene
