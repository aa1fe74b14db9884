// scene::safeNormalize outside the normal float range of dot(v, v): the face normal
// cross(b - a, c - a) of a triangle with edges of 1e10 (|n|^2 ~ 1e40) or 1e-10
// (|n|^2 ~ 1e-40) used to become the zero vector (ambient only) in float.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "phongdiff/scene/PhongModel.hpp"

namespace phongdiff::scene {
namespace {

void expectNear(glm::vec3 a, glm::vec3 b) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], 1e-6f) << k;
}

TEST(SafeNormalize, SquaredLengthAboveFloatRangeIsRescaled) {
  expectNear(safeNormalize(glm::vec3(3e19f, 4e19f, 0.0f)), glm::vec3(0.6f, 0.8f, 0.0f));
  const glm::vec3 a(0.0f), b(1e10f, 0.0f, 0.0f), c(0.0f, 1e10f, 0.0f);
  expectNear(safeNormalize(glm::cross(b - a, c - a)), glm::vec3(0.0f, 0.0f, 1.0f));
}

TEST(SafeNormalize, SquaredLengthBelowFloatRangeIsRescaled) {
  expectNear(safeNormalize(glm::vec3(3e-25f, 4e-25f, 0.0f)), glm::vec3(0.6f, 0.8f, 0.0f));
  const glm::vec3 a(0.0f), b(1e-10f, 0.0f, 0.0f), c(0.0f, 1e-10f, 0.0f);
  expectNear(safeNormalize(glm::cross(b - a, c - a)), glm::vec3(0.0f, 0.0f, 1.0f));
}

// Zero, denormal components (GL flushes them, so both sides must agree on zero) and NaN.
TEST(SafeNormalize, ZeroDenormalAndNanStayZero) {
  EXPECT_EQ(safeNormalize(glm::vec3(0.0f)), glm::vec3(0.0f));
  EXPECT_EQ(safeNormalize(glm::vec3(1e-40f, 0.0f, 0.0f)), glm::vec3(0.0f));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(safeNormalize(glm::vec3(nan, 1.0f, 0.0f)), glm::vec3(0.0f));
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(safeNormalize(glm::vec3(inf, 1.0f, 0.0f)), glm::vec3(0.0f));
}

// The ordinary case is the plain v / sqrt(dot(v, v)), bit for bit.
TEST(SafeNormalize, OrdinaryVectorIsDividedByItsLength) {
  const glm::vec3 v(0.3f, -1.7f, 2.9f);
  EXPECT_EQ(safeNormalize(v), v / std::sqrt(glm::dot(v, v)));
  const glm::dvec3 d(1e-3, 2e-3, -5e-4);
  EXPECT_EQ(safeNormalize(d), d / std::sqrt(glm::dot(d, d)));
}

}  // namespace
}  // namespace phongdiff::scene
