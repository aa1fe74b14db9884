// Values the float renderers cannot carry are refused by the loader with the reason
// (scene/include/phongdiff/scene/Limits.hpp); the largest accepted ones load.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/scene/Limits.hpp"
#include "phongdiff/scene/SceneLoader.hpp"

namespace phongdiff::scene {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::StartsWith;

json baseScene() {
  return json::parse(R"({
    "mesh": {"vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 2]]},
    "material": {"ka": 0.1, "kd": 0.8, "ks": 0.5, "n": 10},
    "camera": {"eye": [0, 0, 5], "lookat": [0, 0, 0], "up": [0, 1, 0], "focal": 35,
               "sensor": [24, 24]},
    "image": {"width": 8, "height": 8},
    "ambient": [0.2, 0.2, 0.2],
    "lights": [{"position": [0, 0, 5], "intensity": [1, 1, 1]}]
  })");
}

void set(json& d, const char* pointer, json v) {
  d[json::json_pointer(pointer)] = std::move(v);
}

std::string errorOf(const json& doc) {
  try {
    loadScene(doc, "", "s.json");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

struct Refused {
  const char* label;
  std::function<void(json&)> edit;
  const char* message;  // the whole message after "s.json: "
};

TEST(SceneLoader, ValuesFloatCannotCarryAreRefusedWithTheReason) {
  const Refused cases[] = {
      {"kd above float", [](json& d) { set(d, "/material/kd", 3.5e38); },
       "/material/kd: expected a number <= 1e+06 (the result is clamped to 1; larger only "
       "overflows float), got 3.5e+38"},
      {"ks component 1e300",
       [](json& d) {
         set(d, "/material/ks", {0, 0, 1e300});
       },
       "/material/ks/2: expected a number <= 1e+06 (the result is clamped to 1; larger only "
       "overflows float), got 1e+300"},
      {"ka just above", [](json& d) { set(d, "/material/ka", 1.0000001e6); },
       "/material/ka: expected a number <= 1e+06 (the result is clamped to 1; larger only "
       "overflows float), got 1e+06"},
      {"n above 1e6", [](json& d) { set(d, "/material/n", 1e7); },
       "/material/n: expected a number <= 1e+06 (a sharper highlight is below float's "
       "resolution), got 1e+07"},
      {"n denormal", [](json& d) { set(d, "/material/n", 1e-40); },
       "/material/n: expected n = 0 or n >= 1e-30 (a smaller n is 0 in float but not in "
       "double), got 1e-40"},
      {"attenuation 1e-300",
       [](json& d) {
         set(d, "/lights/0/attenuation", {0, 0, 1e-300});
       },
       "/lights/0/attenuation/2: expected 0 or a number >= 1e-30 (each must be a normal "
       "float: GL flushes smaller ones to 0), got 1e-300"},
      {"attenuation 1e31",
       [](json& d) {
         set(d, "/lights/0/attenuation", {1e31, 0, 0});
       },
       "/lights/0/attenuation/0: expected a number <= 1e+30 (each must be a normal float), got "
       "1e+31"},
      {"light position", [](json& d) { set(d, "/lights/0/position/1", -2e18); },
       "/lights/0/position/1: expected a coordinate within +-1e+18 (float renderers square "
       "distances), got -2e+18"},
      {"eye", [](json& d) { set(d, "/camera/eye/2", 1e300); },
       "/camera/eye/2: expected a coordinate within +-1e+18 (float renderers square distances), "
       "got 1e+300"},
      {"lookat", [](json& d) { set(d, "/camera/lookat/0", 1e19); },
       "/camera/lookat/0: expected a coordinate within +-1e+18 (float renderers square "
       "distances), got 1e+19"},
      {"up tiny",
       [](json& d) {
         set(d, "/camera/up", {0, 1e-300, 0});
       },
       "/camera/up: expected the largest component of up >= 1e-18 (float renderers must carry "
       "it), got 1e-300"},
      {"eye next to lookat",
       [](json& d) {
         set(d, "/camera/eye", {0, 0, 1e-20});
       },
       "/camera/lookat: expected the largest component of lookat - eye >= 1e-18 (float "
       "renderers must carry it), got 1e-20"},
      // Before: "/camera: cannot fit near/far to a scene of zero extent".
      {"geometry spanning 1e300",
       [](json& d) {
         set(d, "/mesh/vertices", {{-1e300, 0, 0}, {1e300, 0, 0}, {0, 1, 0}});
       },
       "/mesh: expected vertex coordinates within +-1e+18 (float renderers square distances), "
       "vertex 0 is at (-1e+300, 0, 0)"},
      {"transform scale 1e300",
       [](json& d) {
         set(d, "/transform", {{"scale", 1e300}});
       },
       "/transform: expected vertex coordinates within +-1e+18 (float renderers square "
       "distances), vertex 1 is at (1e+300, 0, 0) after the transform"},
      {"transform overflowing to inf",
       [](json& d) {
         set(d, "/transform", {{"scale", 1e300}, {"rotate_deg", {0, 0, 45}}});
         set(d, "/mesh/vertices/0", {0, 1e300, 0});
       },
       "/transform: expected vertex coordinates within +-1e+18 (float renderers square "
       "distances), vertex 0 is at (-inf, inf, 0) after the transform"},
      {"near 1e-300", [](json& d) { set(d, "/camera/near", 1e-300); },
       "/camera/near: expected near >= 1e-18 (float renderers must carry it), got 1e-300"},
      {"far 1e300", [](json& d) { set(d, "/camera/far", 1e300); },
       "/camera/far: expected a number <= 1e+18 (float renderers must carry it), got 1e+300"},
      {"far over near 1e9",
       [](json& d) {
         set(d, "/camera/near", 1e-8);
         set(d, "/camera/far", 10);
       },
       "/camera/far: expected far / near <= 1e+08 (float depth cannot separate surfaces "
       "beyond), got far / near = 10 / 1e-08"},
      {"fovy tiny",
       [](json& d) {
         d["camera"].erase("focal");
         d["camera"].erase("sensor");
         set(d, "/camera/fovy_deg", 1e-300);
       },
       "/camera/fovy_deg: expected tan(fovy_deg / 2) in [1e-06, 1e+06] (the projection's scale "
       "must stay a modest float), got 8.72665e-303"},
      {"focal tiny", [](json& d) { set(d, "/camera/focal", 1e-300); },
       "/camera/focal: expected a focal length >= 1e-18 (float renderers must carry it), got "
       "1e-300"},
      {"focal huge", [](json& d) { set(d, "/camera/focal", 1e300); },
       "/camera/focal: expected a number <= 1e+18 (float renderers must carry it), got 1e+300"},
      {"sensor over focal", [](json& d) { set(d, "/camera/focal", 1e-10); },
       "/camera/sensor/0: expected sensor / (2 focal) in [1e-06, 1e+06] (the projection's "
       "scale must stay a modest float), got 1.2e+11"},
      {"scene too small for float",
       [](json& d) {
         set(d, "/transform", {{"scale", 1e-20}});
         set(d, "/camera/eye", {0, 0, 5e-20});
         set(d, "/camera/lookat", {0, 0, -1});  // |lookat - eye| >= 1e-18
       },
       "/camera: the fitted near 4.28582e-20 is below 1e-18 (float renderers must carry it): the "
       "scene is too small; scale it up or give \"near\""},
      {"all vertices at one point",
       [](json& d) {
         set(d, "/mesh/vertices", {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}});
       },
       "/camera: cannot fit near/far: the scene (radius 0) is too small at its distance from "
       "the eye to separate them in double; give \"near\" and \"far\""},
  };
  for (const Refused& c : cases) {
    json d = baseScene();
    c.edit(d);
    EXPECT_EQ(errorOf(d), std::string("s.json: ") + c.message) << c.label;
  }
}

TEST(SceneLoader, MoreLightsThanTheLimitAreRefused) {
  json d = baseScene();
  const json light = d["lights"][0];
  d["lights"] = json::array();
  for (int i = 0; i < limits::kMaxLights; ++i) d["lights"].push_back(light);
  EXPECT_EQ(errorOf(d), "");
  d["lights"].push_back(light);
  EXPECT_EQ(errorOf(d),
            "s.json: /lights: expected at most 1024 lights, got 1025 (the GL reference carries "
            "them in one uniform block)");
}

// The edges of every limit are accepted.
TEST(SceneLoader, LargestAndSmallestAcceptedValuesLoad) {
  json d = baseScene();
  set(d, "/material", {{"ka", 1e6}, {"kd", {1e6, 0, 1}}, {"ks", 1e6}, {"n", 1e6}});
  set(d, "/lights/0/attenuation", {1e-30, 1e30, 0});
  set(d, "/lights/0/position", {1e18, -1e18, 1e18});
  set(d, "/camera/near", 1e-7);
  set(d, "/camera/far", 10);
  EXPECT_EQ(errorOf(d), "");
  set(d, "/material/n", 1e-30);
  set(d, "/transform", {{"scale", 1e18}});
  set(d, "/camera/eye", {0, 0, 1e18});
  set(d, "/camera/far", 1e18);
  set(d, "/camera/near", 1e10);
  EXPECT_EQ(errorOf(d), "");
  const Scene s = loadScene(d, "", "s.json");
  EXPECT_EQ(s.objects[0].mesh.positions[1], glm::dvec3(1e18, 0, 0));
}

}  // namespace
}  // namespace phongdiff::scene
