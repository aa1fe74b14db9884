// prepareFrame: the rules both renderers take their frame from (docs/scene.md).
#include "phongdiff/scene/PreparedFrame.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "phongdiff/core/InputError.hpp"

namespace phongdiff::scene {
namespace {

// One triangle at depth z (camera space: the camera looks down -z from z = 1).
Object triangleAt(const std::string& name, double z, std::size_t copies = 1) {
  Object o;
  o.name = name;
  o.mesh.positions = {{-1, -1, z}, {1, -1, z}, {0, 1, z}};
  o.mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  for (std::size_t i = 0; i < copies; ++i) o.mesh.triangles.push_back({0, 1, 2});
  o.material.ka = glm::dvec3(0.5);
  o.material.kd = glm::dvec3(0.25);
  o.material.ks = glm::dvec3(0.0);  // no highlight: the specular term is never computed
  return o;
}

Scene twoObjects() {
  Scene s;
  s.sourcePath = "two.json";
  s.camera.eye = {10, 20, 31};
  s.camera.lookat = {10, 20, 30};
  s.objects = {triangleAt("near", 30, 3), triangleAt("far", 25, 5)};
  s.lights.push_back({});
  s.lights[0].position = {10, 25, 40};
  s.lights[0].intensity = glm::dvec3(1);
  s.ambient = glm::dvec3(0.2);
  return s;
}

TEST(PreparedFrame, IdsCountOverObjectsInSceneOrder) {
  const PreparedFrame f = prepareFrame(twoObjects(), RenderOptions{});
  EXPECT_THAT(f.firstPrimitive, ::testing::ElementsAre(0, 3));
  EXPECT_EQ(f.triangleCount, 8u);
  EXPECT_TRUE(f.painterOrder.empty());  // the z-buffer needs no order
}

TEST(PreparedFrame, MovesCameraAndLightsByTheFramesOrigin) {
  const Scene world = twoObjects();
  RenderOptions options;
  options.coordinates = Coordinates::LookAtRelative;
  const PreparedFrame f = prepareFrame(world, options);
  EXPECT_EQ(f.origin, glm::dvec3(10, 20, 30));
  EXPECT_EQ(f.shell.camera.eye, glm::dvec3(0, 0, 1));
  EXPECT_EQ(f.shell.lights[0].position, glm::dvec3(0, 5, 10));
  EXPECT_TRUE(f.shell.objects[0].mesh.positions.empty());  // no mesh is copied
  // A moved vertex lands where the world one did: mvp (p - origin) = world mvp p.
  const glm::dmat4 worldMvp = world.camera.projection() * world.camera.view();
  const glm::dvec3 p(11, 19, 25);
  const glm::dvec4 a = f.mvp * glm::dvec4(p - f.origin, 1.0), b = worldMvp * glm::dvec4(p, 1.0);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(a[i], b[i], 1e-12) << i;
  options.coordinates = Coordinates::CameraRelative;
  EXPECT_EQ(prepareFrame(world, options).origin, glm::dvec3(10, 20, 31));
  options.coordinates = Coordinates::World;
  EXPECT_EQ(prepareFrame(world, options).origin, glm::dvec3(0));
}

TEST(PreparedFrame, PainterOrderIsFarToNear) {
  RenderOptions options;
  options.visibility = Visibility::Painter;
  const PreparedFrame f = prepareFrame(twoObjects(), options);
  ASSERT_EQ(f.painterOrder.size(), 8u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(f.painterOrder[static_cast<std::size_t>(i)].object, 1u);
  for (int i = 5; i < 8; ++i) EXPECT_EQ(f.painterOrder[static_cast<std::size_t>(i)].object, 0u);
}

TEST(PreparedFrame, TermsLeaveOutWhatCannotContribute) {
  RenderOptions options;
  const PreparedFrame f = prepareFrame(twoObjects(), options);
  const PhongTerms<float> t = f.termsOf<float>(0);
  EXPECT_TRUE(t.useAmbient);
  EXPECT_TRUE(t.useDiffuse);
  EXPECT_FALSE(t.useSpecular);  // ks = 0
  ASSERT_EQ(t.lights.size(), 1u);
  EXPECT_EQ(t.lights[0].position, glm::vec3(0, 5, 10));  // in the lookat frame (the default)
  options.terms.ambient = false;
  EXPECT_FALSE(prepareFrame(twoObjects(), options).termsOf<double>(1).useAmbient);
}

TEST(PreparedFrame, BadMeshesAreInputErrorsNamingTheObject) {
  Scene s = twoObjects();
  s.objects[1].mesh.triangles[2] = {0, 3, 1};
  EXPECT_THAT([&] { prepareFrame(s, RenderOptions{}); },
              ::testing::ThrowsMessage<core::InputError>(::testing::HasSubstr(
                  "two.json: /objects/1/mesh: triangle 2: indices within the 3 vertices")));
  s = twoObjects();
  s.objects[0].mesh.colors = {{1, 0, 0}};
  EXPECT_THAT([&] { prepareFrame(s, RenderOptions{}); },
              ::testing::ThrowsMessage<core::InputError>(::testing::HasSubstr(
                  "/objects/0/mesh: no colours or one per vertex (1 for 3 vertices)")));
  s = twoObjects();
  s.objects[0].mesh.normals.pop_back();
  EXPECT_THROW(prepareFrame(s, RenderOptions{}), core::InputError);
  s.objects[0].mesh.normals.clear();  // absent: a renderer may compute them
  EXPECT_NO_THROW(prepareFrame(s, RenderOptions{}));
}

}  // namespace
}  // namespace phongdiff::scene
