#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/scene/Bounds.hpp"
#include "phongdiff/scene/Framing.hpp"
#include "phongdiff/scene/ModelSceneFile.hpp"
#include "phongdiff/scene/SceneLoader.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::scene {
namespace {

using ::testing::HasSubstr;

// A box from (1, -2, 3) to (5, 0, 4), off the origin and longer one way than the others,
// written as six quads.
const char* const kBox =
    "v 1 -2 3\nv 5 -2 3\nv 5 0 3\nv 1 0 3\nv 1 -2 4\nv 5 -2 4\nv 5 0 4\nv 1 0 4\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

// Every vertex's position in normalised device coordinates.
std::vector<glm::dvec3> projected(const Scene& s) {
  std::vector<glm::dvec3> out;
  const glm::dmat4 m = s.camera.projection() * s.camera.view();
  for (const Object& o : s.objects)
    for (const glm::dvec3& p : o.mesh.positions) {
      const glm::dvec4 c = m * glm::dvec4(p, 1.0);
      out.emplace_back(glm::dvec3(c) / c.w);
    }
  return out;
}

TEST(Framing, ModelFileIsInViewWithItsMarginFromEveryView) {
  const test::TempDir dir;
  const std::string obj = dir.write("box.obj", kBox);
  for (const char* name : {"front", "back", "left", "right", "top", "bottom", "iso"}) {
    for (const auto& size : {std::pair{512, 512}, std::pair{300, 200}, std::pair{200, 300}}) {
      SceneDefaults d;
      d.view = *viewNamed(name);
      d.size = size;
      const Scene s = loadScene(obj, d);
      EXPECT_EQ(s.image.width, size.first);
      EXPECT_EQ(s.image.height, size.second);
      double widest = 0.0;
      for (const glm::dvec3 p : projected(s)) {
        // Inside the sphere, whose outline spans kFramingFill of the shorter side.
        const double fx = std::abs(p.x) * std::max(1.0, double(size.first) / size.second);
        const double fy = std::abs(p.y) * std::max(1.0, double(size.second) / size.first);
        EXPECT_LE(std::max(fx, fy), kFramingFill + 1e-9) << name;
        EXPECT_GT(p.z, -1.0);
        EXPECT_LT(p.z, 1.0);
        widest = std::max({widest, fx, fy});
      }
      EXPECT_GT(widest, 0.3) << name << ": the model is not small in the picture";
    }
  }
}

TEST(Framing, AutoViewIsIsoUnlessTheModelIsSeenEdgeOn) {
  const test::TempDir dir;
  // The box: each face shows 1/sqrt(3) of its area from (1, 1, 1).
  const Scene box = loadScene(dir.write("box.obj", kBox));
  EXPECT_NEAR(viewedAreaShare(box, View::Iso), 1.0 / std::sqrt(3.0), 1e-12);
  EXPECT_EQ(autoView(box), View::Iso);
  EXPECT_NEAR(glm::normalize(box.camera.eye - box.camera.lookat).x, 1.0 / std::sqrt(3.0), 1e-12);
  EXPECT_TRUE(box.imported.notes.empty());
  // One triangle whose normal (0, -1, 1) / sqrt(2) is perpendicular to (1, 1, 1): iso sees
  // none of it; front, back, top and bottom each see 1/sqrt(2); front comes first.
  const Scene flat = loadScene(dir.write("flat.obj", "v 1 4 5\nv 1 2 3\nv 4 5 6\nf 1 2 3\n"));
  EXPECT_NEAR(viewedAreaShare(flat, View::Iso), 0.0, 1e-12);
  EXPECT_NEAR(viewedAreaShare(flat, View::Top), 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(viewedAreaShare(flat, View::Left), 0.0, 1e-12);
  EXPECT_EQ(autoView(flat), View::Front);
  EXPECT_NEAR(glm::normalize(flat.camera.eye - flat.camera.lookat).z, 1.0, 1e-12);
  ASSERT_EQ(flat.imported.notes.size(), 1u);
  EXPECT_EQ(flat.imported.notes[0],
            "seen nearly edge-on from iso (0% of its area): framed from front");
  // A view given is kept, edge-on or not.
  SceneDefaults d;
  d.view = View::Iso;
  EXPECT_NEAR(glm::normalize(loadScene(dir.file("flat.obj"), d).camera.eye - flat.camera.lookat).x,
              1.0 / std::sqrt(3.0), 1e-12);
}

TEST(Framing, ViewsLookFromTheirDirections) {
  const test::TempDir dir;
  const std::string obj = dir.write("box.obj", kBox);
  SceneDefaults d;
  d.view = View::Top;
  const Scene top = loadScene(obj, d);
  const glm::dvec3 centre(3, -1, 3.5);
  EXPECT_NEAR(glm::length(top.camera.lookat - centre), 0.0, 1e-12);
  const glm::dvec3 dir0 = glm::normalize(top.camera.eye - centre);
  EXPECT_NEAR(dir0.y, 1.0, 1e-12);
  d.view = View::Left;
  EXPECT_LT(loadScene(obj, d).camera.eye.x, centre.x);
  d.view = View::Iso;
  const glm::dvec3 iso = glm::normalize(loadScene(obj, d).camera.eye - centre);
  EXPECT_NEAR(iso.x, 1.0 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(iso.z, 1.0 / std::sqrt(3.0), 1e-12);
}

TEST(Framing, ModelFileGetsTheRigAndMaterialAt512) {
  const test::TempDir dir;
  const Scene s = loadScene(dir.write("Box.OBJ", kBox));
  EXPECT_EQ(s.name, "Box");
  EXPECT_EQ(s.image.width, 512);
  EXPECT_EQ(s.image.height, 512);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].material.kd, defaultMaterial().kd);
  EXPECT_EQ(s.lights.size(), 3u);
  EXPECT_EQ(s.ambient, glm::dvec3(kDefaultAmbient));
  EXPECT_EQ(s.imported.polygons, 6u);  // the quads
  EXPECT_FALSE(s.modelFile.empty());
  // Every light in front of the model's centre, but the rim light behind it.
  const glm::dvec3 toEye = s.camera.eye - s.camera.lookat;
  int behind = 0;
  for (const Light& l : s.lights) behind += glm::dot(l.position - s.camera.lookat, toEye) < 0;
  EXPECT_EQ(behind, 1);
}

TEST(Framing, SceneFileMayLeaveOutCameraAndLights) {
  const nlohmann::json doc = nlohmann::json::parse(R"({
    "mesh": {"primitive": "cube", "size": 2},
    "material": {"ka": 0.2, "kd": 0.6, "ks": 0.3, "n": 8},
    "image": {"width": 64, "height": 48}})");
  const Scene s = loadScene(doc, ".", "s.json");
  EXPECT_EQ(s.lights.size(), 3u);
  EXPECT_EQ(s.ambient, glm::dvec3(kDefaultAmbient));
  for (const glm::dvec3 p : projected(s)) {
    EXPECT_LE(std::abs(p.y), kFramingFill + 1e-9);
    EXPECT_LE(std::abs(p.x) * 64 / 48, kFramingFill + 1e-9);
  }
}

TEST(Framing, ModelWithoutExtentIsRefused) {
  const nlohmann::json doc = nlohmann::json::parse(R"({
    "mesh": {"vertices": [[1, 2, 3], [1, 2, 3], [1, 2, 3]], "triangles": [[0, 1, 2]]},
    "material": {"ka": 0.2, "kd": 0.6, "ks": 0.3, "n": 8},
    "image": {"width": 64, "height": 48}, "ambient": [0.1, 0.1, 0.1], "lights": []})");
  try {
    loadScene(doc, ".", "s.json");
    FAIL() << "accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "s.json: expected a model with some extent to frame, every vertex is at (1, 2, 3): "
              "no camera can frame it");
  }
}

TEST(Framing, WrittenSceneLoadsBackToTheSameScene) {
  const test::TempDir dir;
  const std::string obj = dir.write("box.obj", kBox);
  std::filesystem::create_directories(dir / "kept");
  SceneDefaults d;
  d.view = View::Bottom;
  d.size = std::pair{320, 200};
  const Scene built = loadScene(obj, d);
  const std::string out = dir.file("kept/box.json");
  const std::string text = modelSceneFileText(built, out);
  EXPECT_THAT(text, HasSubstr("\"file\": \"../box.obj\""));
  dir.write("kept/box.json", text);
  const Scene back = loadScene(out);
  EXPECT_TRUE(back.modelFile.empty());
  EXPECT_EQ(back.name, built.name);
  EXPECT_EQ(back.camera.view(), built.camera.view());
  EXPECT_EQ(back.camera.projection(), built.camera.projection());
  EXPECT_EQ(back.image.width, 320);
  EXPECT_EQ(back.image.height, 200);
  EXPECT_EQ(back.image.background, built.image.background);
  EXPECT_EQ(back.ambient, built.ambient);
  ASSERT_EQ(back.lights.size(), built.lights.size());
  for (std::size_t i = 0; i < back.lights.size(); ++i) {
    EXPECT_EQ(back.lights[i].position, built.lights[i].position);
    EXPECT_EQ(back.lights[i].intensity, built.lights[i].intensity);
  }
  ASSERT_EQ(back.objects.size(), 1u);
  const Object& a = back.objects[0];
  const Object& b = built.objects[0];
  EXPECT_EQ(a.mesh.positions, b.mesh.positions);
  EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
  EXPECT_EQ(a.mesh.normals, b.mesh.normals);
  EXPECT_EQ(a.material.ka, b.material.ka);
  EXPECT_EQ(a.material.kd, b.material.kd);
  EXPECT_EQ(a.material.ks, b.material.ks);
  EXPECT_EQ(a.material.n, b.material.n);
}

}  // namespace
}  // namespace phongdiff::scene
