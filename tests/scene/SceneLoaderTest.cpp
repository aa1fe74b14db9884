#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "phongdiff/scene/Bounds.hpp"
#include "phongdiff/scene/SceneLoader.hpp"
#include "phongdiff/scene/Transform.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::scene {
namespace {

using nlohmann::json;

json triangleScene() {
  return json::parse(R"({
    "mesh": {"vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 2]]},
    "material": {"ka": 0.1, "kd": [0.8, 0.7, 0.6], "ks": 0.5, "n": 10},
    "camera": {"eye": [0, 0, 5], "lookat": [0, 0, 0], "up": [0, 1, 0], "focal": 35,
               "sensor": [24, 18]},
    "image": {"width": 64, "height": 48},
    "ambient": [0.2, 0.3, 0.4],
    "lights": [{"position": [0, 0, 5], "intensity": [1, 0.5, 0], "attenuation": [1, 0.1, 0.01]}]
  })");
}

void expectVec(glm::dvec3 a, glm::dvec3 b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(SceneLoader, SingleMeshFormReadsEveryField) {
  const Scene s = loadScene(triangleScene(), "", "dir/tri.json");
  EXPECT_EQ(s.name, "tri");  // the file stem when "name" is absent
  EXPECT_EQ(s.sourcePath, "dir/tri.json");
  ASSERT_EQ(s.objects.size(), 1u);
  const Mesh& m = s.objects[0].mesh;
  EXPECT_EQ(m.triangles.size(), 1u);
  EXPECT_TRUE(m.colors.empty());  // white
  for (const glm::dvec3& n : m.normals) expectVec(n, {0, 0, 1});
  EXPECT_EQ(s.objects[0].material.ka, glm::dvec3(0.1));
  EXPECT_EQ(s.objects[0].material.kd, glm::dvec3(0.8, 0.7, 0.6));
  EXPECT_EQ(s.objects[0].material.n, 10.0);
  EXPECT_EQ(s.image.width, 64);
  EXPECT_EQ(s.image.background, glm::dvec3(1.0));
  EXPECT_EQ(s.ambient, glm::dvec3(0.2, 0.3, 0.4));
  ASSERT_EQ(s.lights.size(), 1u);
  ASSERT_TRUE(s.lights[0].attenuation.has_value());
  EXPECT_EQ(s.lights[0].attenuation->kq, 0.01);
  EXPECT_EQ(s.lights[0].intensity, glm::dvec3(1, 0.5, 0));
}

TEST(SceneLoader, SeedCameraWithNearFarFittedToTheBoundingSphere) {
  const Scene s = loadScene(triangleScene(), "", "tri.json");
  const BoundingSphere b = boundingSphere(s);
  expectVec(b.centre, {0.5, 0.5, 0.0});
  EXPECT_NEAR(b.radius, std::sqrt(0.5), 1e-12);
  const NearFar nf = fitNearFar({0, 0, 5}, {0, 0, 0}, b.centre, b.radius);
  EXPECT_EQ(s.camera.near, nf.near);
  EXPECT_EQ(s.camera.far, nf.far);
  EXPECT_NEAR(s.camera.right, 12.0 * nf.near / 35.0, 1e-15);
  EXPECT_NEAR(s.camera.top, 9.0 * nf.near / 35.0, 1e-15);
}

TEST(SceneLoader, NearOrFarOverrideTheFitSeparately) {
  json d = triangleScene();
  d["camera"]["near"] = 0.5;
  Scene s = loadScene(d, "", "tri.json");
  const NearFar nf = fitNearFar({0, 0, 5}, {0, 0, 0}, {0.5, 0.5, 0}, std::sqrt(0.5));
  EXPECT_EQ(s.camera.near, 0.5);
  EXPECT_NEAR(s.camera.far, nf.far, 1e-12);
  EXPECT_NEAR(s.camera.right, 12.0 * 0.5 / 35.0, 1e-15);
  d["camera"].erase("near");
  d["camera"]["far"] = 100.0;
  s = loadScene(d, "", "tri.json");
  EXPECT_NEAR(s.camera.near, nf.near, 1e-12);
  EXPECT_EQ(s.camera.far, 100.0);
}

TEST(SceneLoader, FovyCameraTakesItsAspectFromTheImage) {
  json d = triangleScene();
  d["camera"].erase("focal");
  d["camera"].erase("sensor");
  d["camera"]["fovy_deg"] = 60.0;
  const Scene s = loadScene(d, "", "tri.json");
  EXPECT_NEAR(s.camera.top, s.camera.near * std::tan(glm::radians(30.0)), 1e-15);
  EXPECT_NEAR(s.camera.right / s.camera.top, 64.0 / 48.0, 1e-12);
}

TEST(SceneLoader, ObjectsFormWithDefaultMaterialNamesAndColour) {
  json d = triangleScene();
  d["objects"] = json::array({
      {{"name", "first"}, {"mesh", d["mesh"]}},
      {{"mesh", {{"primitive", "cube"}, {"color", {0.1, 0.2, 0.3}}}},
       {"material", {{"ka", 0}, {"kd", 1}, {"ks", 0}, {"n", 0}}}},
  });
  d.erase("mesh");
  const Scene s = loadScene(d, "", "two.json");
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].name, "first");
  EXPECT_EQ(s.objects[1].name, "object1");
  EXPECT_EQ(s.objects[0].material.kd, glm::dvec3(0.8, 0.7, 0.6));  // the top-level default
  EXPECT_EQ(s.objects[1].material.kd, glm::dvec3(1.0));
  EXPECT_EQ(s.objects[1].material.ks, glm::dvec3(0.0));
  ASSERT_EQ(s.objects[1].mesh.colors.size(), 24u);
  for (const glm::dvec3& c : s.objects[1].mesh.colors) EXPECT_EQ(c, glm::dvec3(0.1, 0.2, 0.3));
  EXPECT_EQ(s.triangleCount(), 13u);
}

Scene transformed(const json& transform, json vertices) {
  json d = triangleScene();
  d["mesh"]["vertices"] = std::move(vertices);
  d["objects"] = json::array({{{"mesh", d["mesh"]}, {"transform", transform}}});
  d.erase("mesh");
  return loadScene(d, "", "t.json");
}

TEST(SceneLoader, RotationAppliesXThenYThenZ) {
  // (0, 1, 0): X by 90 gives (0, 0, 1), then Y by 90 gives (1, 0, 0). Y first would
  // leave it on the Y axis and X would then take it to (0, 0, 1).
  const Scene s = transformed({{"rotate_deg", {90, 90, 0}}}, {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}});
  expectVec(s.objects[0].mesh.positions[0], {1, 0, 0});
  // Z last: (1, 0, 0) -> X: (1, 0, 0) -> Y by 90: (0, 0, -1) -> Z by 90: (0, 0, -1).
  const Scene z = transformed({{"rotate_deg", {0, 90, 90}}}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  expectVec(z.objects[0].mesh.positions[0], {0, 0, -1});
  expectVec(z.objects[0].mesh.positions[1], {-1, 0, 0});
}

TEST(SceneLoader, ScaleThenTranslate) {
  const Scene s = transformed({{"scale", {2, 3, 4}}, {"translate", {1, 1, 1}}},
                              {{1, 1, 1}, {0, 0, 0}, {1, 0, 0}});
  expectVec(s.objects[0].mesh.positions[0], {3, 4, 5});
  expectVec(s.objects[0].mesh.positions[1], {1, 1, 1});
  const Scene u = transformed({{"scale", 2}}, {{1, 1, 1}, {0, 0, 0}, {1, 0, 0}});
  expectVec(u.objects[0].mesh.positions[0], {2, 2, 2});
}

TEST(SceneLoader, NormalsAreComputedAfterTheTransform) {
  json d = triangleScene();
  d["objects"] = json::array({{{"mesh", {{"primitive", "plane"}, {"subdivisions", 2}}},
                               {"transform", {{"rotate_deg", {90, 0, 0}}}}}});
  d.erase("mesh");
  const Scene s = loadScene(d, "", "p.json");
  for (const glm::dvec3& n : s.objects[0].mesh.normals) expectVec(n, {0, 0, 1});
}

TEST(SceneLoader, MeshFileIsRelativeToTheSceneFileAndColourOverridesIt) {
  const phongdiff::test::TempDir dir;
  std::filesystem::create_directories(dir.file("meshes"));
  dir.write("meshes/tri.obj", "v 0 0 0 1 0 0\nv 1 0 0 1 0 0\nv 0 1 0 1 0 0\nf 1 2 3\n");
  json d = triangleScene();
  d["mesh"] = {{"file", "meshes/tri.obj"}};
  Scene s = loadScene(dir.write("scene.json", d.dump()));
  ASSERT_EQ(s.objects[0].mesh.colors.size(), 3u);
  EXPECT_EQ(s.objects[0].mesh.colors[0], glm::dvec3(1, 0, 0));
  d["mesh"]["color"] = {0, 1, 0};
  s = loadScene(dir.write("scene.json", d.dump()));
  EXPECT_EQ(s.objects[0].mesh.colors[2], glm::dvec3(0, 1, 0));
}

TEST(SceneLoader, DefaultSceneIsBuiltInAndWithinBudget) {
  const Scene s = defaultScene();
  EXPECT_EQ(s.name, "default");
  EXPECT_GE(s.objects.size(), 4u);
  EXPECT_EQ(s.lights.size(), 3u);
  EXPECT_LT(s.triangleCount(), 20000u);
  std::set<double> exponents;
  for (const Object& o : s.objects) {
    exponents.insert(o.material.n);
    for (const glm::dvec3& n : o.mesh.normals) EXPECT_NEAR(glm::length(n), 1.0, 1e-12);
  }
  EXPECT_GE(exponents.size(), 3u);  // different materials
  EXPECT_GT(s.camera.far, s.camera.near);
  // The same text as the repository's file.
  const Scene fromFile = loadScene(std::string(PHONGDIFF_SOURCE_DIR) + "/data/scenes/default.json");
  EXPECT_EQ(fromFile.triangleCount(), s.triangleCount());
  EXPECT_EQ(fromFile.camera.near, s.camera.near);
}

TEST(SceneLoader, EveryRepositorySceneLoads) {
  int count = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(PHONGDIFF_SOURCE_DIR) + "/data/scenes")) {
    if (entry.path().extension() != ".json") continue;
    EXPECT_NO_THROW(loadScene(entry.path().string())) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 3);
}

TEST(SceneLoader, H3SceneLoads) {
  const std::string path = std::string(PHONGDIFF_SHARED_DATA) + "/h3/scene.json";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present";
  const Scene s = loadScene(path);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].mesh.positions.size(), 4998u);
  EXPECT_EQ(s.objects[0].mesh.colors.size(), 4998u);
  EXPECT_EQ(s.triangleCount(), 9999u);
  EXPECT_EQ(s.lights.size(), 3u);
  const BoundingSphere b = boundingSphere(s);
  const NearFar nf = fitNearFar({0, 0, 15000}, {0, 0, 0}, b.centre, b.radius);
  EXPECT_EQ(s.camera.near, nf.near);
  EXPECT_EQ(s.camera.far, nf.far);
  EXPECT_NEAR(s.camera.right, 7.5 * nf.near / 70.0, 1e-12);
}

}  // namespace
}  // namespace phongdiff::scene
