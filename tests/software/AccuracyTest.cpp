// How close the float path and the oracle are to the exact model (docs/accuracy.md, appendix B).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "TestScenes.hpp"
#include "phongdiff/scene/SceneLoader.hpp"

namespace phongdiff::software {
namespace {

// Largest |a - b| over R, G, B of the pixels both images cover.
double maxError(const core::Image& a, const core::Image& b) {
  double worst = 0.0;
  for (std::size_t p = 0; p < a.primitive.size(); ++p)
    if (a.primitive[p] >= 0 && b.primitive[p] >= 0)
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(double(a.rgba[4 * p + c]) - double(b.rgba[4 * p + c])));
  return worst;
}

double meanSquaredError(const core::Image& a, const core::Image& b) {
  double sum = 0.0;
  for (std::size_t p = 0; p < a.primitive.size(); ++p)
    for (int c = 0; c < 3; ++c) {
      const double d = double(a.rgba[4 * p + c]) - double(b.rgba[4 * p + c]);
      sum += d * d;
    }
  return sum / (3.0 * double(a.primitive.size()));
}

// The plane z = -1 facing the eye at the origin; 65 x 65 pixels so that pixel (32, 32)
// has its centre exactly on the axis: p = (0, 0, -1), N = V = (0, 0, 1). Light at
// (0, 3, 3): L = (0, 0.6, 0.8), N.L = 0.8, R = (0, -0.6, 0.8), R.V = 0.8, (R.V)^2 = 0.64.
// I = ka Ia c + kd c 0.8 + ks 0.64 = 0.02 c + 0.4 c + 0.16 = 0.42 c + 0.16.
scene::Scene handScene() {
  scene::Scene s = test::makeScene(65, 65);
  s.ambient = glm::dvec3(0.2);
  s.lights.push_back({{0.0, 3.0, 3.0}, glm::dvec3(1.0), std::nullopt});
  scene::Material m;
  m.ka = glm::dvec3(0.1);
  m.kd = glm::dvec3(0.5);
  m.ks = glm::dvec3(0.25);
  m.n = 2.0;
  const glm::dvec3 c(1.0, 0.5, 0.25);
  test::addObject(s, {{-0.9, -0.9, -1.0}, {0.9, -0.9, -1.0}, {0.0, 0.9, -1.0}}, {{0, 1, 2}},
                  {c, c, c}, m);
  return s;
}

TEST(Accuracy, OracleMatchesHandComputedPhongValueOnAxis) {
  const double expected[3] = {0.58, 0.37, 0.265};  // 0.42 c + 0.16, c = (1, 0.5, 0.25)
  for (scene::Coordinates frame : {scene::Coordinates::World, scene::Coordinates::CameraRelative,
                                   scene::Coordinates::LookAtRelative}) {
    scene::RenderOptions o;
    o.coordinates = frame;
    const core::Image oracle = test::renderScene(handScene(), o, Precision::Double);
    const core::Image flt = test::renderScene(handScene(), o, Precision::Float);
    o.planes = scene::Planes::Precise;
    const core::Image precise = test::renderScene(handScene(), o, Precision::Float);
    ASSERT_EQ(oracle.primitive[32 * 65 + 32], 0);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(test::at(oracle, 32, 32)[c], expected[c], 1e-7);  // float storage only
      EXPECT_NEAR(test::at(flt, 32, 32)[c], expected[c], 2e-6);
      EXPECT_NEAR(test::at(precise, 32, 32)[c], expected[c], 2e-6);
    }
  }
}

TEST(Accuracy, MovedOriginsKeepWorldCoverageAndIdsOnDefaultScene) {
  const scene::Scene s = scene::defaultScene();
  for (scene::Shading sh : {scene::Shading::Gouraud, scene::Shading::Phong, scene::Shading::Flat}) {
    scene::RenderOptions o;
    o.shading = sh;
    o.coordinates = scene::Coordinates::World;
    const core::Image world = test::renderScene(s, o);
    EXPECT_GT(test::covered(world), 0);
    for (scene::Coordinates frame :
         {scene::Coordinates::CameraRelative, scene::Coordinates::LookAtRelative}) {
      o.coordinates = frame;
      const core::Image moved = test::renderScene(s, o);
      EXPECT_EQ(world.primitive, moved.primitive);
      EXPECT_LT(maxError(world, moved), 2e-4);  // each within 6e-5 of the oracle (measured)
    }
  }
}

TEST(Accuracy, PrecisePlanesAreCloserToTheOracleThanLlvmpipePlanes) {
  // Measured on the default scene, phong: 129.6 dB (llvmpipe planes), 132.2 dB (precise).
  const scene::Scene s = scene::defaultScene();
  scene::RenderOptions o;
  const core::Image oracle = test::renderScene(s, o, Precision::Double);
  const core::Image llvm = test::renderScene(s, o);
  o.planes = scene::Planes::Precise;
  const core::Image precise = test::renderScene(s, o);
  EXPECT_EQ(precise.primitive, oracle.primitive);
  EXPECT_LT(meanSquaredError(precise, oracle), 0.8 * meanSquaredError(llvm, oracle));
}

TEST(Accuracy, CameraRelativeFloatStaysNearOracleAtOffset1e5WhileWorldFails) {
  const std::string path = PHONGDIFF_SOURCE_DIR "/data/hard/offset_1e5.json";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present";
  const scene::Scene s = scene::loadScene(path);
  scene::RenderOptions o;
  o.coordinates = scene::Coordinates::CameraRelative;
  const core::Image exact = test::renderScene(s, o, Precision::Double);
  const core::Image relative = test::renderScene(s, o);
  o.coordinates = scene::Coordinates::World;
  const core::Image world = test::renderScene(s, o);
  o.coordinates = scene::Coordinates::LookAtRelative;
  const core::Image lookat = test::renderScene(s, o);
  // Measured: camera- and lookat-relative float max 1.2e-5, 0 id mismatches; world float
  // max 0.59, 1410 pixels showing another triangle, 52 coverage mismatches.
  EXPECT_EQ(relative.primitive, exact.primitive);
  EXPECT_LT(maxError(relative, exact), 1e-4);
  EXPECT_EQ(lookat.primitive, exact.primitive);
  EXPECT_LT(maxError(lookat, exact), 1e-4);
  long idMismatch = 0;
  for (std::size_t p = 0; p < world.primitive.size(); ++p)
    idMismatch += world.primitive[p] != exact.primitive[p];
  EXPECT_GT(idMismatch, 100);
  EXPECT_GT(maxError(world, exact), 1e-2);
}

// A unit sphere at the origin seen from 1e5 away through a 0.005 degree lens, lights
// beside it: eye-relative positions are ~1e5 (float step 8e-3), so l - p loses bits.
TEST(Accuracy, TelephotoViewLosesShadingPrecisionInCameraFrameButNotInLookAtFrame) {
  scene::Scene s = test::makeScene(128, 128);
  const double distance = 1e5;
  s.camera = scene::fovyCamera(
      {0, 0, distance}, {0, 0, 0}, {0, 1, 0},
      2.0 * glm::degrees(std::atan(std::tan(glm::radians(20.0)) * 6.0 / distance)), 1.0,
      distance - 2.0, distance + 2.0);
  s.ambient = glm::dvec3(0.2);
  s.lights.push_back({{4.0, 5.0, 6.0}, glm::dvec3(1.0), std::nullopt});
  scene::Material m;
  m.ka = glm::dvec3(0.1);
  m.kd = glm::dvec3(0.7);
  m.ks = glm::dvec3(0.5);
  m.n = 20.0;
  test::addSphere(s, glm::dvec3(0.0), 1.0, 24, 48, m);
  scene::RenderOptions o;
  o.coordinates = scene::Coordinates::LookAtRelative;
  const core::Image exact = test::renderScene(s, o, Precision::Double);
  const core::Image lookat = test::renderScene(s, o);
  o.coordinates = scene::Coordinates::CameraRelative;
  const core::Image camera = test::renderScene(s, o);
  ASSERT_GT(test::covered(exact), 128 * 128 / 10);  // the sphere fills about 1/6
  // Coverage survives in both frames (camera-relative keeps relative precision).
  EXPECT_EQ(camera.primitive, exact.primitive);
  EXPECT_EQ(lookat.primitive, exact.primitive);
  // Measured here: lookat 1.7e-6, camera 1.1e-3 (tele_1e5 at 256 x 256: 5.4e-6, 4.7e-3).
  EXPECT_LT(maxError(lookat, exact), 5e-5);
  EXPECT_GT(maxError(camera, exact), 3e-4);
}

}  // namespace
}  // namespace phongdiff::software
