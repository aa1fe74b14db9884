// The scene's JSON text: nesting depth and duplicate keys, refused with their place.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/scene/SceneLoader.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::scene {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const char* const kScene = R"({
  "mesh": {"vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 2]]},
  "material": {"ka": 0.1, "kd": 0.8, "ks": 0.5, "n": 10},
  "camera": {"eye": [0, 0, 5], "lookat": [0, 0, 0], "up": [0, 1, 0], "fovy_deg": 40},
  "image": {"width": 8, "height": 8},
  "ambient": [0.2, 0.2, 0.2],
  "lights": [{"position": [0, 0, 5], "intensity": [1, 1, 1]}]
})";

std::string errorOf(const std::string& path) {
  try {
    loadScene(path);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

std::string errorOf(const json& doc) {
  try {
    loadScene(doc, "", "mem.json");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

std::string nested(int depth, const std::string& inner = "") {
  return std::string(static_cast<std::size_t>(depth), '[') + inner +
         std::string(static_cast<std::size_t>(depth), ']');
}

// The 65th bracket is the first too deep: column 65 on line 1. Before the limit this
// crashed (the message's dump of the value recursed 100,000 deep).
TEST(SceneLoader, NestingDeeperThan64IsRefusedAtTheBracket) {
  const phongdiff::test::TempDir dir;
  const std::string path = dir.write("deep.json", nested(100000));
  EXPECT_EQ(errorOf(path), path + ": line 1, column 65: expected JSON nested at most 64 deep");
  const std::string inObject = dir.write("deep2.json", "{\n \"image\": " + nested(100000) + "}");
  EXPECT_EQ(errorOf(inObject),
            inObject + ": line 2, column 74: expected JSON nested at most 64 deep");
}

TEST(SceneLoader, NestingOf64IsParsedAndReportedAsTheWrongValue) {
  const phongdiff::test::TempDir dir;
  const std::string path = dir.write("deep64.json", nested(64));
  EXPECT_THAT(errorOf(path), StartsWith(path + ": /: expected an object, got array [[[["));
}

TEST(SceneLoader, BracketsInsideStringsDoNotCountAsNesting) {
  json doc = json::parse(kScene);
  doc["description"] = std::string(1000, '[') + "\\\"" + std::string(1000, '{');
  const phongdiff::test::TempDir dir;
  const std::string path = dir.write("strings.json", doc.dump());
  EXPECT_EQ(errorOf(path), "");
}

// A document built by the caller is walked without recursion too, and the place is
// the JSON path of the first value too deep.
TEST(SceneLoader, CallerBuiltDocumentDeeperThan64IsRefusedWithItsPath) {
  json doc = json::parse(kScene);
  doc["image"] = json::parse(nested(100000));  // nlohmann parses and frees it iteratively
  std::string path = "/image";
  for (int i = 0; i < 63; ++i) path += "/0";
  EXPECT_EQ(errorOf(doc), "mem.json: " + path + ": expected JSON nested at most 64 deep");
  doc["image"] = json::parse(nested(63));
  EXPECT_THAT(errorOf(doc), StartsWith("mem.json: /image: expected an object"));
}

struct Duplicate {
  const char* from;  // replaced once in kScene ...
  const char* to;    // ... by this
  const char* place;
};

TEST(SceneLoader, DuplicateKeyIsRefusedWithItsPath) {
  const Duplicate cases[] = {
      {R"("eye": [0, 0, 5],)", R"("eye": [0, 0, 5], "eye": [0, 0, 6],)", "/camera/eye"},
      {R"("ambient")", R"("ambient": [0, 0, 0], "ambient")", "/ambient"},
      {R"("intensity": [1, 1, 1])", R"("intensity": [1, 1, 1], "position": [1, 1, 1])",
       "/lights/0/position"},
      {R"("ka": 0.1,)", R"("ka": 0.1, "k\u0061": 0.2,)", "/material/ka"},  // same key escaped
      {R"("triangles": [[0, 1, 2]])", R"("triangles": [[0, 1, 2]], "vertices": [])",
       "/mesh/vertices"},
  };
  const phongdiff::test::TempDir dir;
  for (const Duplicate& c : cases) {
    std::string text = kScene;
    text.replace(text.find(c.from), std::string(c.from).size(), c.to);
    const std::string path = dir.write("dup.json", text);
    EXPECT_EQ(errorOf(path), path + ": " + c.place + ": duplicate key (given twice in one object)")
        << c.to;
  }
}

TEST(SceneLoader, SameKeyInSiblingObjectsIsNotADuplicate) {
  std::string text = kScene;
  const std::string light = R"({"position": [0, 0, 5], "intensity": [1, 1, 1]})";
  text.replace(text.find(light), light.size(), light + ", " + light);
  const phongdiff::test::TempDir dir;
  EXPECT_EQ(errorOf(dir.write("siblings.json", text)), "");
}

// A duplicate deep inside arrays of arrays names every index on the way.
TEST(SceneLoader, DuplicateKeyPathCountsArrayElements) {
  std::string text = kScene;
  const std::string lights = R"("lights": [)";
  text.replace(text.find(lights), lights.size(),
               lights + R"({"position": [[1], {"a": 1}], "intensity": [0, 0, 0]}, )" +
                   R"({"position": [0, 0, 1], "intensity": [[0, {"b": 1, "b": 2}]]}, )");
  const phongdiff::test::TempDir dir;
  const std::string path = dir.write("deepdup.json", text);
  EXPECT_EQ(errorOf(path),
            path + ": /lights/1/intensity/0/1/b: duplicate key (given twice in one object)");
}

}  // namespace
}  // namespace phongdiff::scene
