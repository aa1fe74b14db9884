#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "phongdiff/scene/Camera.hpp"

namespace phongdiff::scene {
namespace {

void expectNear(const glm::dmat4& a, const glm::dmat4& b, double tol) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      EXPECT_NEAR(a[c][r], b[c][r], tol) << "column " << c << " row " << r;
}

// Window coordinates as GL computes them (y up) from a world point.
glm::dvec3 toWindow(const Camera& cam, glm::dvec3 p, int width, int height) {
  const glm::dvec4 clip = cam.projection() * cam.view() * glm::dvec4(p, 1.0);
  const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
  return {(ndc.x * 0.5 + 0.5) * width, (ndc.y * 0.5 + 0.5) * height, ndc.z * 0.5 + 0.5};
}

TEST(Camera, ViewAndProjectionEqualGlmLookAtAndFrustum) {
  const glm::dvec3 eye(3.0, -2.0, 7.5), lookat(0.5, 1.0, -1.0), up(0.1, 1.0, 0.2);
  const Camera cam = seedCamera(eye, lookat, up, 70.0, {15.0, 10.0}, 2.0, 40.0);
  expectNear(cam.view(), glm::lookAt(eye, lookat, up), 1e-6);
  const double s = 2.0 / 70.0;
  expectNear(cam.projection(), glm::frustum(-7.5 * s, 7.5 * s, -5.0 * s, 5.0 * s, 2.0, 40.0), 1e-6);
}

TEST(Camera, SeedPointLandsOnSensorAtFocalOverDepth) {
  // Camera at z = 10 looking at the origin: world (1, 0.5, 0) is camera (1, 0.5, -10),
  // on the sensor at (50 * 1 / 10, 50 * 0.5 / 10) = (5, 2.5) mm. The 36 x 24 mm sensor
  // covers 360 x 240 pixels: x = (5 + 18) / 36 * 360 = 230, row from the top
  // (12 - 2.5) / 24 * 240 = 95, so GL's window y (up) is 240 - 95 = 145.
  const Camera cam = seedCamera({0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 50.0, {36.0, 24.0}, 1.0, 100.0);
  const glm::dvec3 w = toWindow(cam, {1.0, 0.5, 0.0}, 360, 240);
  EXPECT_NEAR(w.x, 230.0, 1e-9);
  EXPECT_NEAR(w.y, 145.0, 1e-9);
  EXPECT_NEAR(240.0 - w.y, 95.0, 1e-9);
  // The near and far planes map to depth 0 and 1.
  EXPECT_NEAR(toWindow(cam, {0, 0, 9}, 360, 240).z, 0.0, 1e-12);
  EXPECT_NEAR(toWindow(cam, {0, 0, -90}, 360, 240).z, 1.0, 1e-12);
}

TEST(Camera, FovyCameraSpansTheFieldOfViewWithAspect) {
  // 90 degrees vertically, aspect 2: a point 45 degrees up lands on the top edge, and one
  // at x = 2 |z| on the right edge.
  const Camera cam = fovyCamera({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 90.0, 2.0, 0.5, 10.0);
  EXPECT_NEAR(toWindow(cam, {0.0, 3.0, -3.0}, 200, 100).y, 100.0, 1e-9);
  EXPECT_NEAR(toWindow(cam, {6.0, 0.0, -3.0}, 200, 100).x, 200.0, 1e-9);
  EXPECT_NEAR(cam.top, 0.5, 1e-12);
  EXPECT_NEAR(cam.right, 1.0, 1e-12);
}

TEST(FitNearFar, SphereInFrontGetsItsDepthWidenedByOnePercent) {
  const NearFar nf = fitNearFar({0, 0, 10}, {0, 0, 0}, {0, 0, 0}, 1.0);
  EXPECT_NEAR(nf.near, 10.0 - 1.01, 1e-12);
  EXPECT_NEAR(nf.far, 10.0 + 1.01, 1e-12);
}

TEST(FitNearFar, OffAxisSphereUsesDepthAlongTheViewDirection) {
  const NearFar nf = fitNearFar({0, 0, 10}, {0, 0, 0}, {5, -3, 0}, 1.0);
  EXPECT_NEAR(nf.near, 8.99, 1e-12);
  EXPECT_NEAR(nf.far, 11.01, 1e-12);
}

TEST(FitNearFar, EyeInsideSphereKeepsFarOverNearAtTenThousand) {
  const NearFar nf = fitNearFar({0, 0, 0.5}, {0, 0, 0}, {0, 0, 0}, 2.0);
  EXPECT_NEAR(nf.far, 0.5 + 2.02, 1e-12);
  EXPECT_NEAR(nf.near, nf.far * 1e-4, 1e-15);
  EXPECT_GT(nf.far, nf.near);
}

TEST(FitNearFar, SphereBehindTheEyeStillGivesAValidRange) {
  const NearFar nf = fitNearFar({0, 0, 10}, {0, 0, 20}, {0, 0, 0}, 1.0);
  EXPECT_GT(nf.near, 0.0);
  EXPECT_GT(nf.far, nf.near);
}

}  // namespace
}  // namespace phongdiff::scene
