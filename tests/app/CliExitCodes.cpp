// Every exit code of the command line (docs/cli.md) and every bad-input case of
// docs/scene.md: exit 2, one line on stderr naming the file and the fault, no output left behind.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include <nlohmann/json.hpp>

#include "CliRun.hpp"

namespace phongdiff::test {
namespace {
using ::testing::HasSubstr;

using nlohmann::json;

const char* kTriangleObj =
    "# one triangle facing +z\n"
    "v -1 -1 0 1 0 0\n"
    "v 1 -1 0 0 1 0\n"
    "v 0 1 0 0 0 1\n"
    "f 1 2 3\n";

json validScene() {
  return json::parse(R"({
    "name": "tri",
    "mesh": {"file": "tri.obj"},
    "camera": {"eye": [0, 0, 5], "lookat": [0, 0, 0], "up": [0, 1, 0], "focal": 35, "sensor": [36, 36]},
    "image": {"width": 64, "height": 64, "background": [0, 0, 0]},
    "material": {"ka": 0.1, "kd": 0.8, "ks": 0.5, "n": 10},
    "ambient": [0.2, 0.2, 0.2],
    "lights": [{"position": [2, 2, 5], "intensity": [1, 1, 1]}]
  })");
}

// A scene directory with tri.obj and scene.json (optionally mutated).
struct SceneDir {
  TempDir dir;
  std::string scene;
  explicit SceneDir(const std::function<void(json&)>& mutate = {},
                    const std::string& obj = kTriangleObj) {
    json j = validScene();
    if (mutate) mutate(j);
    dir.write("tri.obj", obj);
    dir.write("scene.json", j.dump(2));
    scene = (dir / "scene.json").string();
  }
  std::string out(const std::string& name) const { return (dir / name).string(); }
};

// 'path' followed by a space, for building command lines.
std::string quoted(const std::string& path) {
  std::string q;
  q.reserve(path.size() + 3);
  q.append(1, '\'').append(path).append("' ");
  return q;
}

struct BadInput {
  const char* name;
  std::function<void(json&)> mutate;
  std::string obj;       // mesh text; kTriangleObj when empty
  const char* expected;  // a part of the message that names the place
};

void PrintTo(const BadInput& c, std::ostream* os) {
  *os << c.name;
}

class CliBadScene : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliBadScene, ExitsTwoWithOneLineNamingFileAndPlaceAndWritesNothing) {
  const BadInput& c = GetParam();
  SceneDir s(c.mutate, c.obj.empty() ? kTriangleObj : c.obj);
  const auto before = s.dir.entries();
  const CliResult r = runPhongdiff("render '" + s.scene + "' -o '" + s.out("out.png") + "'");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  // A fault in the scene names the scene file; a fault in a mesh names the mesh file.
  const char* file =
      c.obj.empty() && std::string(c.name) != "MissingMeshFile" ? "scene.json" : ".obj";
  EXPECT_THAT(r.err, HasSubstr(file)) << "names no file: " << r.err;
  EXPECT_THAT(r.err, HasSubstr(c.expected)) << "expected '" << c.expected << "' in: " << r.err;
  EXPECT_EQ(s.dir.entries(), before) << "output or a temporary file was left behind";
}

const std::string kBadObjIndex = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n";
const std::string kMalformedObj = "v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n";
const std::string kEmptyObj = "# nothing here\n";

INSTANTIATE_TEST_SUITE_P(
    SceneFaults, CliBadScene,
    ::testing::Values(
        // A missing "camera" is framed (docs/scene.md), a missing "image" is refused.
        BadInput{"MissingImage", [](json& j) { j.erase("image"); }, "", "image"},
        BadInput{"WrongType", [](json& j) { j["image"]["width"] = "wide"; }, "", "/image/width"},
        BadInput{"NonFinite", [](json& j) { j["camera"]["focal"] = "nan"; }, "", "/camera/focal"},
        BadInput{"IntensityAboveOne",
                 [](json& j) {
                   j["lights"][0]["intensity"] = {1.5, 1, 1};
                 },
                 "", "/lights/0/intensity"},
        BadInput{"AmbientNegative",
                 [](json& j) {
                   j["ambient"] = {-0.1, 0, 0};
                 },
                 "", "/ambient"},
        BadInput{"EyeEqualsLookat",
                 [](json& j) {
                   j["camera"]["eye"] = {0, 0, 0};
                 },
                 "", "/camera"},
        BadInput{"UpParallelToView",
                 [](json& j) {
                   j["camera"]["up"] = {0, 0, 1};
                 },
                 "", "/camera"},
        BadInput{"NegativeExponent", [](json& j) { j["material"]["n"] = -1; }, "", "/material/n"},
        BadInput{"MissingMeshFile", [](json& j) { j["mesh"]["file"] = "absent.obj"; }, "",
                 "absent.obj"},
        BadInput{"MeshIndexOutOfRange", {}, kBadObjIndex, "line 4"},
        BadInput{"MalformedMesh", {}, kMalformedObj, "line 2"},
        BadInput{"EmptyMesh", {}, kEmptyObj, "tri.obj"},
        BadInput{"UnknownPrimitive",
                 [](json& j) {
                   j["mesh"] = {{"primitive", "teapot"}};
                 },
                 "", "teapot"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Cli, MalformedJsonNamesTheLine) {
  TempDir d;
  d.write("scene.json", "{\n  \"name\": \"x\",\n  \"mesh\": \n}\n");
  const CliResult r = runPhongdiff("render '" + (d / "scene.json").string() + "' -o '" +
                                   (d / "o.png").string() + "'");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("scene.json")) << r.err;
  EXPECT_THAT(r.err, HasSubstr("line 4")) << r.err;
}

TEST(Cli, MissingSceneFileExitsTwo) {
  TempDir d;
  const CliResult r = runPhongdiff("render '" + (d / "nope.json").string() + "' -o '" +
                                   (d / "o.png").string() + "'");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("nope.json")) << r.err;
  EXPECT_TRUE(d.entries().empty());
}

TEST(Cli, UnknownOptionExitsTwo) {
  const CliResult r = runPhongdiff("render --bogus -o x.png");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("--bogus")) << r.err;
}

TEST(Cli, UnknownSubcommandAndNoSubcommandExitTwo) {
  EXPECT_EQ(runPhongdiff("paint").exitCode, 2);
  EXPECT_EQ(runPhongdiff("").exitCode, 2);
}

TEST(Cli, HelpExitsZero) {
  const CliResult r = runPhongdiff("--help");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_THAT(r.out, HasSubstr("check"));
}

TEST(Cli, BadOptionValuesExitTwo) {
  SceneDir s;
  for (const std::string& opt : std::vector<std::string>{
           "--shader toon", "--terms ambient,glow", "--interp cubic", "--visibility raytrace",
           "--planes exact", "--coordinates polar", "--glsl-pow fast", "--size 0x64", "--size 64",
           "--threads -1", "--backend swiftshader", "--renderer vulkan", "--repeat -2"}) {
    const CliResult r =
        runPhongdiff("render '" + s.scene + "' " + opt + " -o '" + s.out("o.png") + "'");
    EXPECT_EQ(r.exitCode, 2) << opt << ": " << r.err;
    EXPECT_EQ(r.errLines(), 1) << opt << ": " << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(s.out("o.png")));
}

TEST(Cli, UnwritableOutputExitsTwoBeforeRendering) {
  SceneDir s;
  // Root can write anywhere, so "not writable" is a parent that is a file or does not exist.
  for (const std::string& out : std::vector<std::string>{
           s.out("tri.obj") + "/o.png", s.out("missing/dir/o.png"), s.out("o.tiff")}) {
    const CliResult r = runPhongdiff("render '" + s.scene + "' -o '" + out + "'");
    EXPECT_EQ(r.exitCode, 2) << out;
    EXPECT_EQ(r.errLines(), 1) << r.err;
  }
  const CliResult r = runPhongdiff("check '" + s.scene + "' --out '" + s.out("tri.obj") + "/d'");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_EQ(s.dir.entries(), (std::vector<std::string>{"scene.json", "tri.obj"}));
}

TEST(Cli, RenderWritesTheImageAndRepeatReportsFrameTimes) {
  SceneDir s;
  const CliResult r =
      runPhongdiff("render '" + s.scene + "' --repeat 3 -o '" + s.out("o.exr") + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(s.out("o.exr")));
  EXPECT_THAT(r.err, HasSubstr("frame_ms median=")) << r.err;
  EXPECT_THAT(r.err, HasSubstr("n=3")) << r.err;
}

TEST(Cli, CompareExitCodesFollowThresholds) {
  SceneDir s;
  ASSERT_EQ(
      runPhongdiff("render '" + s.scene + "' --shader phong -o '" + s.out("p.exr") + "'").exitCode,
      0);
  ASSERT_EQ(
      runPhongdiff("render '" + s.scene + "' --shader flat -o '" + s.out("f.exr") + "'").exitCode,
      0);
  ASSERT_EQ(runPhongdiff("render '" + s.scene + "' --size 32x32 -o '" + s.out("small.exr") + "'")
                .exitCode,
            0);
  const std::string p = quoted(s.out("p.exr")), f = quoted(s.out("f.exr"));

  const CliResult same =
      runPhongdiff("compare " + p + p + "--min-psnr 100 --json '" + s.out("m.json") + "'");
  EXPECT_EQ(same.exitCode, 0) << same.err;
  const auto m = nlohmann::json::parse(std::ifstream(s.out("m.json")));
  EXPECT_TRUE(m.at("identical").get<bool>());
  EXPECT_TRUE(m.at("psnr_db").is_null());

  EXPECT_EQ(runPhongdiff("compare " + p + f).exitCode, 0) << "no threshold given: no failure";
  EXPECT_EQ(runPhongdiff("compare " + p + f + "--min-psnr 200").exitCode, 1);
  EXPECT_EQ(runPhongdiff("compare " + p + f + "--max-error 0").exitCode, 1);
  EXPECT_EQ(runPhongdiff("compare " + p + f + "--max-error 1").exitCode, 0);

  const CliResult sizes = runPhongdiff("compare " + p + "'" + s.out("small.exr") + "'");
  EXPECT_EQ(sizes.exitCode, 2);
  EXPECT_EQ(sizes.errLines(), 1) << sizes.err;
  const CliResult missing = runPhongdiff("compare " + p + "'" + s.out("none.exr") + "'");
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_THAT(missing.err, HasSubstr("none.exr")) << missing.err;
}

TEST(Cli, CheckWritesAllOutputsAndHonoursThresholds) {
  SceneDir s;
  const std::string out = s.out("check");
  const CliResult ok = runPhongdiff("check '" + s.scene + "' --out '" + out + "'");
  ASSERT_EQ(ok.exitCode, 0) << ok.out << ok.err;
  for (const char* f : {"software.png", "software.exr", "gl.png", "gl.exr", "heatmap.png",
                        "signed.png", "summary.png", "oracle.exr", "metrics.json"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  EXPECT_THAT(ok.out, HasSubstr("PSNR")) << ok.out;
  const auto m = nlohmann::json::parse(std::ifstream(out + "/metrics.json"));
  EXPECT_TRUE(m.at("pass").get<bool>());
  // The oracle shares coverage with the software renderer: no coverage mismatch against it.
  EXPECT_EQ(m.at("vs_oracle").at("software").at("coverage_mismatch").get<long>(), 0);
  EXPECT_THAT(ok.out, HasSubstr("vs the exact model")) << ok.out;
  EXPECT_THAT(m.at("renderers").at("gl").at("description").get<std::string>(),
              HasSubstr("llvmpipe"));

  // --max-error 0 fails exactly when the two renders differ at all.
  const bool identical = m.at("metrics").at("identical").get<bool>();
  const CliResult strict =
      runPhongdiff("check '" + s.scene + "' --out '" + out + "' --max-error 0");
  EXPECT_EQ(strict.exitCode, identical ? 0 : 1) << strict.out;
}

}  // namespace
}  // namespace phongdiff::test
