// Every fault of a scene file is an InputError "FILE: PLACE: what was expected".
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/scene/SceneLoader.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::scene {
namespace {
using ::testing::Not;

using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::StartsWith;

json baseScene() {
  return json::parse(R"({
    "name": "t",
    "mesh": {"vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 2]]},
    "material": {"ka": 0.1, "kd": 0.8, "ks": 0.5, "n": 10},
    "camera": {"eye": [0, 0, 5], "lookat": [0, 0, 0], "up": [0, 1, 0], "focal": 35,
               "sensor": [24, 24]},
    "image": {"width": 64, "height": 48, "background": [1, 1, 1]},
    "ambient": [0.2, 0.2, 0.2],
    "lights": [{"position": [0, 0, 5], "intensity": [1, 1, 1]},
               {"position": [1, 1, 5], "intensity": [0.5, 0.5, 0.5]}]
  })");
}

struct Case {
  const char* label;
  std::function<void(json&)> edit;
  const char* place;     // expected after "FILE: "
  const char* expected;  // part of what follows
};

void set(json& d, const char* pointer, json v) {
  d[json::json_pointer(pointer)] = std::move(v);
}
void erase(json& d, const char* parent, const char* key) {
  d[json::json_pointer(parent)].erase(key);
}

json objectsScene() {
  json d = baseScene();
  d["objects"] = json::array({{{"name", "a"}, {"mesh", d["mesh"]}}});
  d.erase("mesh");
  return d;
}

const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      {"intensity above one",
       [](json& d) {
         set(d, "/lights/1/intensity", {0.5, 1.5, 0});
       },
       "/lights/1/intensity/1", "expected a value in [0, 1], got 1.5"},
      {"intensity not a triple", [](json& d) { set(d, "/lights/1/intensity", 1); },
       "/lights/1/intensity", "expected an RGB array"},
      {"ambient negative", [](json& d) { set(d, "/ambient/2", -0.1); }, "/ambient/2",
       "expected a value in [0, 1]"},
      {"ka negative", [](json& d) { set(d, "/material/ka", -0.1); }, "/material/ka",
       "expected a number >= 0"},
      {"kd component negative",
       [](json& d) {
         set(d, "/material/kd", {0.1, -1, 0});
       },
       "/material/kd/1", "expected a number >= 0"},
      {"ks as a string", [](json& d) { set(d, "/material/ks", "1"); }, "/material/ks",
       "expected a number or an array of 3 numbers, got the string \"1\""},
      {"n negative", [](json& d) { set(d, "/material/n", -1); }, "/material/n",
       "expected a number >= 0"},
      {"material missing", [](json& d) { d.erase("material"); }, "/", "missing key \"material\""},
      {"NaN written as null", [](json& d) { set(d, "/camera/eye/1", nullptr); }, "/camera/eye/1",
       "expected a number, got null (NaN and Inf are written as null)"},
      {"number as string", [](json& d) { set(d, "/lights/0/position/0", "0"); },
       "/lights/0/position/0", "expected a number, got the string"},
      {"missing up", [](json& d) { erase(d, "/camera", "up"); }, "/camera", "missing key \"up\""},
      {"eye equals lookat",
       [](json& d) {
         set(d, "/camera/lookat", {0, 0, 5});
       },
       "/camera/lookat", "expected lookat different from eye"},
      {"up parallel to view",
       [](json& d) {
         set(d, "/camera/up", {0, 0, -3});
       },
       "/camera/up", "expected up not parallel"},
      {"up zero",
       [](json& d) {
         set(d, "/camera/up", {0, 0, 0});
       },
       "/camera/up", "expected up not parallel"},
      {"width zero", [](json& d) { set(d, "/image/width", 0); }, "/image/width",
       "expected an integer in 1..16384, got 0"},
      {"width too big", [](json& d) { set(d, "/image/width", 16385); }, "/image/width",
       "expected an integer in 1..16384"},
      {"width fractional", [](json& d) { set(d, "/image/width", 64.5); }, "/image/width",
       "expected an integer in 1..16384, got number 64.5"},
      {"height negative", [](json& d) { set(d, "/image/height", -48); }, "/image/height",
       "expected an integer in 1..16384"},
      {"background out of range", [](json& d) { set(d, "/image/background/2", 2); },
       "/image/background/2", "expected a value in [0, 1]"},
      {"focal zero", [](json& d) { set(d, "/camera/focal", 0); }, "/camera/focal",
       "expected a number > 0"},
      {"sensor zero", [](json& d) { set(d, "/camera/sensor/1", 0); }, "/camera/sensor/1",
       "expected a sensor size > 0"},
      {"sensor one number", [](json& d) { set(d, "/camera/sensor", 24); }, "/camera/sensor",
       "expected an array of 2 numbers"},
      {"fovy 180",
       [](json& d) {
         erase(d, "/camera", "focal");
         erase(d, "/camera", "sensor");
         set(d, "/camera/fovy_deg", 180);
       },
       "/camera/fovy_deg", "expected a field of view in (0, 180) degrees"},
      {"fovy and focal", [](json& d) { set(d, "/camera/fovy_deg", 40); }, "/camera/fovy_deg",
       "expected either \"fovy_deg\" or \"focal\" + \"sensor\""},
      {"near zero", [](json& d) { set(d, "/camera/near", 0); }, "/camera/near",
       "expected a number > 0"},
      {"far not beyond near",
       [](json& d) {
         set(d, "/camera/near", 2);
         set(d, "/camera/far", 1);
       },
       "/camera/far", "expected far > near"},
      {"near beyond fitted far", [](json& d) { set(d, "/camera/near", 100); }, "/camera/near",
       "expected near < far"},
      {"far before fitted near", [](json& d) { set(d, "/camera/far", 0.01); }, "/camera/far",
       "expected far > near"},
      {"attenuation all zero",
       [](json& d) {
         set(d, "/lights/0/attenuation", {0, 0, 0});
       },
       "/lights/0/attenuation", "not all zero"},
      {"attenuation negative",
       [](json& d) {
         set(d, "/lights/0/attenuation", {1, -1, 0});
       },
       "/lights/0/attenuation/1", "expected a number >= 0"},
      {"lights not an array", [](json& d) { set(d, "/lights", json::object()); }, "/lights",
       "expected an array"},
      {"unknown top-level key", [](json& d) { set(d, "/lihgts", json::array()); }, "/lihgts",
       "unknown key"},
      {"unknown camera key", [](json& d) { set(d, "/camera/fov", 40); }, "/camera/fov",
       "unknown key"},
      {"name not a string", [](json& d) { set(d, "/name", 5); }, "/name", "expected a string"},
      {"unknown primitive",
       [](json& d) {
         set(d, "/mesh", {{"primitive", "teapot"}});
       },
       "/mesh/primitive", "unknown primitive \"teapot\""},
      {"sphere rings",
       [](json& d) {
         set(d, "/mesh", {{"primitive", "uv_sphere"}, {"rings", 1}});
       },
       "/mesh/rings", "expected an integer in 2..1024"},
      {"torus without hole",
       [](json& d) {
         set(d, "/mesh", {{"primitive", "torus"}, {"major_radius", 1}, {"minor_radius", 2}});
       },
       "/mesh/minor_radius", "expected minor_radius < major_radius"},
      {"cube size",
       [](json& d) {
         set(d, "/mesh", {{"primitive", "cube"}, {"size", -1}});
       },
       "/mesh/size", "expected a number > 0"},
      {"icosphere subdivisions",
       [](json& d) {
         set(d, "/mesh", {{"primitive", "icosphere"}, {"subdivisions", 9}});
       },
       "/mesh/subdivisions", "expected an integer in 0..8"},
      {"primitive unknown parameter",
       [](json& d) {
         set(d, "/mesh", {{"primitive", "plane"}, {"radius", 1}});
       },
       "/mesh/radius", "unknown key"},
      {"index out of range", [](json& d) { set(d, "/mesh/triangles/0/2", 3); },
       "/mesh/triangles/0/2", "expected an integer in 0..2, got 3"},
      {"empty mesh", [](json& d) { set(d, "/mesh/triangles", json::array()); }, "/mesh/triangles",
       "expected at least one triangle"},
      {"mesh form missing", [](json& d) { set(d, "/mesh", json::object()); }, "/mesh",
       "expected exactly one of \"file\", \"primitive\" or \"vertices\""},
      {"mesh colour out of range",
       [](json& d) {
         set(d, "/mesh/color", {2, 0, 0});
       },
       "/mesh/color/0", "expected a value in [0, 1]"},
      {"mesh and objects",
       [](json& d) {
         d["objects"] = json::array({{{"mesh", d["mesh"]}}});
       },
       "/mesh", "expected either \"mesh\" or \"objects\""},
      {"objects empty",
       [](json& d) {
         d = objectsScene();
         d["objects"] = json::array();
       },
       "/objects", "expected at least one object"},
      {"object without material and no default",
       [](json& d) {
         d = objectsScene();
         d.erase("material");
       },
       "/objects/0", "missing key \"material\""},
      {"scale zero",
       [](json& d) {
         d = objectsScene();
         set(d, "/objects/0/transform", {{"scale", 0}});
       },
       "/objects/0/transform/scale", "expected a number > 0"},
      {"scale mirrored",
       [](json& d) {
         d = objectsScene();
         set(d, "/objects/0/transform", {{"scale", {1, -1, 1}}});
       },
       "/objects/0/transform/scale/1", "expected a scale > 0"},
      {"rotation of two numbers",
       [](json& d) {
         d = objectsScene();
         set(d, "/objects/0/transform", {{"rotate_deg", {1, 2}}});
       },
       "/objects/0/transform/rotate_deg", "expected an array of 3 numbers"},
      {"mesh as a bare string", [](json& d) { set(d, "/mesh", "h3.obj"); }, "/mesh",
       "expected an object, got the string \"h3.obj\""},
      {"material key missing", [](json& d) { erase(d, "/material", "ka"); }, "/material",
       "missing key \"ka\""},
      {"light without position", [](json& d) { erase(d, "/lights/1", "position"); }, "/lights/1",
       "missing key \"position\""},
      {"root not an object", [](json& d) { d = json::array(); }, "/", "expected an object"},
  };
  return all;
}

class SceneLoaderErrors : public ::testing::TestWithParam<std::size_t> {};

TEST_P(SceneLoaderErrors, MessageNamesFilePlaceAndExpectation) {
  const Case& c = cases()[GetParam()];
  json doc = baseScene();
  c.edit(doc);
  const phongdiff::test::TempDir dir;
  const std::string path = dir.write("scene.json", doc.dump(2));
  try {
    loadScene(path);
    FAIL() << c.label << ": no error";
  } catch (const core::InputError& e) {
    const std::string msg = e.what();
    EXPECT_THAT(msg, StartsWith(path + ": " + c.place + ": ")) << c.label;
    EXPECT_THAT(msg, HasSubstr(c.expected)) << c.label;
    EXPECT_THAT(msg, Not(HasSubstr("\n"))) << "one line";
  }
}

INSTANTIATE_TEST_SUITE_P(AllFaults, SceneLoaderErrors,
                         ::testing::Range<std::size_t>(0, cases().size()));

TEST(SceneLoaderErrorList, BaseSceneIsValid) {
  EXPECT_NO_THROW(loadScene(baseScene(), "", "base.json"));
  EXPECT_NO_THROW(loadScene(objectsScene(), "", "base.json"));
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneLoaderErrorsMore, NonFiniteNumberInADocument) {
  json d = baseScene();
  d["ambient"][0] = std::nan("");
  EXPECT_EQ(errorOf([&] { loadScene(d, "", "mem.json"); }),
            "mem.json: /ambient/0: expected a finite number");
  d = baseScene();
  d["camera"]["focal"] = INFINITY;
  EXPECT_EQ(errorOf([&] { loadScene(d, "", "mem.json"); }),
            "mem.json: /camera/focal: expected a finite number");
}

TEST(SceneLoaderErrorsMore, MissingFileIsNamed) {
  const phongdiff::test::TempDir dir;
  EXPECT_THAT(errorOf([&] { loadScene(dir.file("nope.json")); }),
              StartsWith(dir.file("nope.json") + ": cannot read"));
}

TEST(SceneLoaderErrorsMore, DirectoryIsNotAReadableFile) {
  const phongdiff::test::TempDir dir;
  std::filesystem::create_directories(dir.file("sub.json"));
  EXPECT_EQ(errorOf([&] { loadScene(dir.file("sub.json")); }),
            dir.file("sub.json") + ": cannot read: not a regular file");
}

TEST(SceneLoaderErrorsMore, MalformedJsonGivesLineAndColumn) {
  const phongdiff::test::TempDir dir;
  const std::string path = dir.write("bad.json", "{\n  \"name\": \"x\",\n  oops\n}\n");
  EXPECT_THAT(errorOf([&] { loadScene(path); }),
              StartsWith(path + ": line 3, column 3: malformed JSON (syntax error"));
}

TEST(SceneLoaderErrorsMore, NumberOverflowGivesItsPosition) {
  const phongdiff::test::TempDir dir;
  json d = baseScene();
  std::string text = d.dump(1);
  text.replace(text.find("0.2"), 3, "1e400");
  const std::string path = dir.write("big.json", text);
  const std::string msg = errorOf([&] { loadScene(path); });
  EXPECT_THAT(msg, StartsWith(path + ": line "));
  EXPECT_THAT(msg, HasSubstr("expected a finite number"));
}

TEST(SceneLoaderErrorsMore, MeshFileFaultsNameTheMeshFileAndLine) {
  const phongdiff::test::TempDir dir;
  dir.write("bad.obj", "v 0 0 0\nv 1 0\n");
  json d = baseScene();
  d["mesh"] = {{"file", "bad.obj"}};
  const std::string path = dir.write("scene.json", d.dump());
  EXPECT_EQ(errorOf([&] { loadScene(path); }),
            dir.file("bad.obj") +
                ": line 2: expected 3 (x y z), 4 (x y z w) or 6 (x y z r g b) numbers after 'v'");
  d["mesh"] = {{"file", "missing.obj"}};
  dir.write("scene.json", d.dump());
  EXPECT_THAT(errorOf([&] { loadScene(path); }),
              StartsWith(dir.file("missing.obj") + ": cannot read"));
}

}  // namespace
}  // namespace phongdiff::scene
