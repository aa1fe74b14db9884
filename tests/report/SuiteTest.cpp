// Suite files: what a valid suite resolves to, and every fault named by file and JSON pointer.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/report/Suite.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::report {
namespace {
using ::testing::HasSubstr;

namespace fs = std::filesystem;
using test::TempDir;

// The InputError message of loading `suiteText` (a suite in `dir` beside scene.json).
std::string loadError(const TempDir& dir, const std::string& suiteText) {
  const std::string path = dir.write("suite.json", suiteText);
  try {
    Suite::load(path);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

class SuiteTest : public ::testing::Test {
 protected:
  void SetUp() override { dir.write("scene.json", "{}"); }  // loaded only when run
  TempDir dir;
};

TEST_F(SuiteTest, ResolvesScenesGoldensAndOptionsAgainstTheSuiteFile) {
  const Suite s = Suite::load(dir.write("suite.json", R"({
    "name": "mine", "goldens": "g",
    "cases": [
      {"name": "a", "scene": "scene.json", "tolerance": "exact"},
      {"name": "b", "scene": "scene.json", "renderer": "gl", "shader": "gouraud",
       "terms": "diffuse", "size": "96x64", "tolerance": "piglit"},
      {"name": "c", "scene": "scene.json", "command": "run {scene} {out}",
       "golden_renderer": "oracle", "out_format": "exr", "timeout_seconds": 5,
       "tolerance": "exact"}]})"));
  EXPECT_EQ(s.name, "mine");
  EXPECT_EQ(s.goldens, (dir.path() / "g").string());
  ASSERT_EQ(s.cases.size(), 3u);
  EXPECT_EQ(s.cases[0].scene, (dir.path() / "scene.json").string());
  EXPECT_EQ(s.cases[0].golden, (dir.path() / "g" / "a.software.exr").string());
  EXPECT_EQ(s.cases[0].where, "/cases/0");
  EXPECT_EQ(s.cases[1].goldenKey(), "b.gl");
  EXPECT_EQ(s.cases[1].options.shading, scene::Shading::Gouraud);
  EXPECT_FALSE(s.cases[1].options.terms.ambient);
  EXPECT_TRUE(s.cases[1].options.terms.diffuse);
  ASSERT_TRUE(s.cases[1].size.has_value());
  EXPECT_EQ(*s.cases[1].size, std::make_pair(96, 64));
  EXPECT_EQ(s.cases[1].tolerance.preset, "piglit");
  EXPECT_EQ(s.cases[2].goldenKey(), "c.oracle");
  EXPECT_EQ(s.cases[2].outExtension, ".exr");
  EXPECT_DOUBLE_EQ(s.cases[2].timeoutSeconds, 5.0);
}

TEST_F(SuiteTest, UnknownKeyIsNamedByItsPointer) {
  const std::string e = loadError(dir, R"({"name": "s", "goldens": "g", "cases": [
      {"name": "a", "scene": "scene.json", "tolerance": "exact", "shadr": "phong"}]})");
  EXPECT_THAT(e, HasSubstr("suite.json: /cases/0/shadr: unknown key")) << e;
}

TEST_F(SuiteTest, MissingSceneFileIsNamed) {
  const std::string e = loadError(dir, R"({"name": "s", "goldens": "g", "cases": [
      {"name": "a", "scene": "scene.json", "tolerance": "exact"},
      {"name": "b", "scene": "nope.json", "tolerance": "exact"}]})");
  EXPECT_THAT(e, HasSubstr("suite.json: /cases/1/scene: no such scene file")) << e;
}

TEST_F(SuiteTest, MissingRequiredKeyIsNamed) {
  const std::string e = loadError(dir, R"({"name": "s", "goldens": "g", "cases": [
      {"name": "a", "tolerance": "exact"}]})");
  EXPECT_THAT(e, HasSubstr("suite.json: /cases/0: missing key \"scene\"")) << e;
}

TEST_F(SuiteTest, UnknownPresetIsNamedByItsPointer) {
  const std::string e = loadError(dir, R"({"name": "s", "goldens": "g", "cases": [
      {"name": "a", "scene": "scene.json", "tolerance": "pigglit"}]})");
  EXPECT_THAT(e, HasSubstr("suite.json: /cases/0/tolerance")) << e;
  EXPECT_THAT(e, HasSubstr("pigglit")) << e;
}

TEST_F(SuiteTest, UnknownShaderWordIsRefused) {
  const std::string e = loadError(dir, R"({"name": "s", "goldens": "g", "cases": [
      {"name": "a", "scene": "scene.json", "tolerance": "exact", "shader": "toon"}]})");
  EXPECT_THAT(e, HasSubstr("/cases/0/shader: expected gouraud | phong | flat")) << e;
}

TEST_F(SuiteTest, DuplicateCaseNamesAreRefused) {
  const std::string e = loadError(dir, R"({"name": "s", "goldens": "g", "cases": [
      {"name": "a", "scene": "scene.json", "tolerance": "exact"},
      {"name": "a", "scene": "scene.json", "tolerance": "exact", "renderer": "gl"}]})");
  EXPECT_THAT(e, HasSubstr("/cases/1/name: case \"a\" is already at /cases/0")) << e;
}

TEST_F(SuiteTest, CaseNameThatCannotNameAFileIsRefused) {
  const std::string e = loadError(dir, R"({"name": "s", "goldens": "g", "cases": [
      {"name": "../up", "scene": "scene.json", "tolerance": "exact"}]})");
  EXPECT_THAT(e, HasSubstr("/cases/0/name: expected a name of letters")) << e;
}

TEST_F(SuiteTest, CommandMustWriteOut) {
  const std::string e = loadError(dir, R"({"name": "s", "goldens": "g", "cases": [
      {"name": "a", "scene": "scene.json", "tolerance": "exact", "command": "true {scene}"}]})");
  EXPECT_THAT(e, HasSubstr("/cases/0/command: expected the command to write {out}")) << e;
}

TEST_F(SuiteTest, RendererOnlyKeysAndCommandOnlyKeysDoNotMix) {
  EXPECT_THAT(loadError(dir, R"({"name": "s", "goldens": "g", "cases": [
      {"name": "a", "scene": "scene.json", "tolerance": "exact", "golden_renderer": "gl"}]})"),
              HasSubstr("/cases/0/golden_renderer: only a case with a command"));
  EXPECT_THAT(loadError(dir, R"({"name": "s", "goldens": "g", "cases": [
      {"name": "a", "scene": "scene.json", "tolerance": "exact", "command": "x {out}",
       "renderer": "gl"}]})"),
              HasSubstr("/cases/0/renderer: a case with a command has no renderer"));
}

TEST_F(SuiteTest, DuplicateKeyIsRefused) {
  const std::string e = loadError(dir, R"({"name": "s", "name": "t", "goldens": "g",
      "cases": [{"name": "a", "scene": "scene.json", "tolerance": "exact"}]})");
  EXPECT_THAT(e, HasSubstr("suite.json: key \"name\": duplicate key")) << e;
}

TEST_F(SuiteTest, MalformedJsonAndEmptyCasesAreRefused) {
  EXPECT_THAT(loadError(dir, R"({"name": "s", )"), HasSubstr("suite.json: byte"));
  EXPECT_THAT(loadError(dir, R"({"name": "s", "goldens": "g", "cases": []})"),
              HasSubstr("suite.json: /cases: expected a non-empty array"));
}

TEST_F(SuiteTest, BadSizeIsRefused) {
  const std::string e = loadError(dir, R"({"name": "s", "goldens": "g", "cases": [
      {"name": "a", "scene": "scene.json", "tolerance": "exact", "size": "96x0"}]})");
  EXPECT_THAT(e, HasSubstr("/cases/0/size: expected WxH")) << e;
}

}  // namespace
}  // namespace phongdiff::report
