// compare on phongdiff's own EXRs sorts differences by cause as check does (the ids travel
// in the file), and `compare A --scene SCENE` renders B itself (docs/cli.md).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "CliRun.hpp"

namespace phongdiff::test {
namespace {
using ::testing::HasSubstr;

using nlohmann::json;

// 'path' and a space, for building command lines.
std::string q(const std::string& path) {
  return "'" + path + "' ";
}

void run(const std::string& args) {
  const CliResult r = runPhongdiff(args);
  ASSERT_EQ(r.exitCode, 0) << args << "\n" << r.err;
}

json readJson(const std::string& path) {
  return json::parse(slurp(path));
}

const std::string kDefaultScene = std::string(PHONGDIFF_SOURCE_DIR) + "/data/scenes/default.json";

TEST(CliCompareScene, CompareOfTwoRenderedExrsReportsTheVisibilityClass) {
  // Painter's order gets the depth order of the default scene's objects wrong in places:
  // other triangles visible, which only the ids can tell from shading.
  TempDir dir;
  run("render --size 160x120 -o " + q(dir.file("z.exr")));
  run("render --size 160x120 --visibility painter -o " + q(dir.file("p.exr")));
  const CliResult r = runPhongdiff("compare " + q(dir.file("z.exr")) + q(dir.file("p.exr")) +
                                   " --json " + q(dir.file("m.json")));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json m = readJson(dir.file("m.json"));
  EXPECT_TRUE(m["classes"]["ids"].get<bool>());
  EXPECT_GT(m["classes"]["visibility"]["pixels"].get<long>(), 0);
  EXPECT_THAT(r.out, HasSubstr("by cause: coverage")) << r.out;
  EXPECT_THAT(r.out, HasSubstr("same triangle: PSNR")) << r.out;
}

TEST(CliCompareScene, CompareOfChecksExrsGivesChecksMetrics) {
  TempDir dir;
  run("check --size 120x90 --out " + q(dir.file("check")));
  run("compare " + q(dir.file("check/software.exr")) + q(dir.file("check/gl.exr")) + " --json " +
      q(dir.file("m.json")));
  const json fromCheck = readJson(dir.file("check/metrics.json"))["metrics"];
  const json fromCompare = readJson(dir.file("m.json"));
  ASSERT_TRUE(fromCheck["classes"]["ids"].get<bool>());
  for (const auto& [key, value] : fromCheck.items()) EXPECT_EQ(fromCompare[key], value) << key;
}

TEST(CliCompareScene, PngAgainstSceneGivesTheFiguresOfTheRenderedFile) {
  TempDir dir;
  run("render --size 96x72 -o " + q(dir.file("a.png")));
  run("render --renderer gl --size 96x72 -o " + q(dir.file("gl.exr")));
  run("compare " + q(dir.file("a.png")) + q(dir.file("gl.exr")) + " --json " +
      q(dir.file("files.json")));
  // No --size: the reference is rendered at A's size; GL is the default renderer.
  const CliResult r = runPhongdiff("compare " + q(dir.file("a.png")) + "--scene default --json " +
                                   q(dir.file("scene.json")));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("vs gl render of default (96x72)")) << r.out;
  const json files = readJson(dir.file("files.json"));
  json scene = readJson(dir.file("scene.json"));
  // The JSON says what B is, and is otherwise the files' JSON; what made the GL image
  // (docs/metrics.md) is its description and gl_* keys.
  json reference = scene["reference"];
  for (const char* key : {"description", "gl_platform", "gl_device", "gl_backend", "gl_vendor",
                          "gl_renderer", "gl_version", "gl_device_detail"})
    reference.erase(key);
  EXPECT_EQ(reference, (json{{"scene", "default"}, {"renderer", "gl"}, {"shading", "phong"}}));
  EXPECT_EQ(scene["reference"]["gl_renderer"].get<std::string>().rfind("llvmpipe", 0), 0u);
  scene.erase("reference");
  EXPECT_EQ(scene, files);
  EXPECT_FALSE(files["classes"]["ids"].get<bool>());  // a PNG has none
  EXPECT_GT(files["mse"].get<double>(), 0.0);
}

TEST(CliCompareScene, ExrAgainstSceneFileWithRenderOptionsGivesTheFiguresOfTheRenderedFile) {
  TempDir dir;
  run("render " + q(kDefaultScene) + " --size 80x60 -o " + q(dir.file("a.exr")));
  const std::string options = " --renderer oracle --shader gouraud --size 80x60";
  run("render " + q(kDefaultScene) + options + " -o " + q(dir.file("b.exr")));
  run("compare " + q(dir.file("a.exr")) + q(dir.file("b.exr")) + " --json " +
      q(dir.file("files.json")));
  run("compare " + q(dir.file("a.exr")) + " --scene " + q(kDefaultScene) + options + " --json " +
      q(dir.file("scene.json")));
  const json files = readJson(dir.file("files.json"));
  json scene = readJson(dir.file("scene.json"));
  EXPECT_EQ(scene["reference"]["renderer"], "oracle");
  EXPECT_EQ(scene["reference"]["shading"], "gouraud");
  scene.erase("reference");
  EXPECT_EQ(scene, files);
  EXPECT_TRUE(files["classes"]["ids"].get<bool>());
  EXPECT_GT(files["classes"]["shading"]["pixels"].get<long>(), 0);
}

TEST(CliCompareScene, RenderAgainstItsOwnSceneIsIdentical) {
  TempDir dir;
  run("render --size 64x48 --shader flat -o " + q(dir.file("a.exr")));
  const CliResult r = runPhongdiff("compare " + q(dir.file("a.exr")) +
                                   " --scene default --renderer software --shader flat --json " +
                                   q(dir.file("m.json")));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("identical images")) << r.out;
  const json m = readJson(dir.file("m.json"));
  EXPECT_TRUE(m["identical"].get<bool>());
  EXPECT_EQ(m["classes"]["visibility"]["pixels"].get<long>(), 0);
}

struct Refusal {
  const char* name;
  std::string args;      // after "compare A.png"; A.png is 32x24
  const char* expected;  // part of the one line on stderr
};

void PrintTo(const Refusal& c, std::ostream* os) {
  *os << c.name;
}

class CliCompareSceneRefuses : public ::testing::TestWithParam<Refusal> {};

TEST_P(CliCompareSceneRefuses, ExitsTwoWithOneLineAndWritesNothing) {
  TempDir dir;
  run("render --size 32x24 -o " + q(dir.file("a.png")));
  const std::string args = GetParam().args + " --json " + q(dir.file("m.json"));
  const CliResult r = runPhongdiff("compare " + q(dir.file("a.png")) + args);
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr(GetParam().expected)) << r.err;
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.png"});
}

INSTANTIATE_TEST_SUITE_P(
    BadUse, CliCompareSceneRefuses,
    ::testing::Values(
        Refusal{"SceneAndSecondImage", " b.png --scene default",
                "expected a second image or --scene, not both"},
        Refusal{"NeitherSceneNorSecondImage", "", "expected two images A B, or A --scene SCENE"},
        Refusal{"EmptyScene", " --scene ''", "--scene: expected a scene file or 'default'"},
        Refusal{"SizeNotTheImages", " --scene default --size 64x64",
                "--size 64x64: differs from the size of "},
        Refusal{"RenderOptionWithoutScene", " a.png --shader flat",
                "--shader: a render option of compare --scene"},
        Refusal{"UnknownRenderer", " --scene default --renderer vulkan",
                "--renderer: expected software, gl or oracle"}));

TEST(CliCompareScene, SizeMismatchNamesBothSizes) {
  TempDir dir;
  run("render --size 32x24 -o " + q(dir.file("a.png")));
  const CliResult r =
      runPhongdiff("compare " + q(dir.file("a.png")) + "--scene default --size 64x64");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_THAT(r.err,
              HasSubstr("--size 64x64: differs from the size of " + dir.file("a.png") + ", 32x24"))
      << r.err;
}

TEST(CliCompareScene, OutputOverTheSceneFileIsRefused) {
  TempDir dir;
  run("render --size 32x24 -o " + q(dir.file("a.png")));
  const std::string scene = dir.write("scene.json", slurp(kDefaultScene));
  const CliResult r = runPhongdiff("compare " + q(dir.file("a.png")) + "--scene " + q(scene) +
                                   " --json " + q(scene));
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_THAT(r.err, HasSubstr("is also an input of this run")) << r.err;
  EXPECT_EQ(slurp(scene), slurp(kDefaultScene));
}

}  // namespace
}  // namespace phongdiff::test
