// The command line's GL platforms (docs/cli.md, docs/gl_reference.md): --gl-platform and
// --gl-device on the commands that draw with GL, `info`, `--version`, the provenance keys
// of the outputs, and the faults (exit 3 when the GL reference cannot run here, exit 2 for
// a bad word), each one line on stderr.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "CliRun.hpp"
#include "phongdiff/gl_reference/GlOptions.hpp"

namespace phongdiff::test {
namespace {

using nlohmann::json;
using testing::HasSubstr;
using testing::Not;

const std::string kSphere = std::string(PHONGDIFF_SOURCE_DIR) + "/data/scenes/sphere.json";

json readJson(const std::filesystem::path& p) {
  return json::parse(slurp(p));
}

TEST(CliGlPlatform, VersionPrintsTheProjectVersion) {
  const CliResult r = runPhongdiff("--version");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, std::string("phongdiff ") + PHONGDIFF_VERSION + "\n");
}

TEST(CliGlPlatform, InfoListsEglsSoftwareDeviceRunningTheReference) {
  const CliResult text = runPhongdiff("info");
  EXPECT_EQ(text.exitCode, 0) << text.err;
  EXPECT_THAT(text.out, HasSubstr("Mesa's software device (EGL_MESA_device_software)"));
  EXPECT_THAT(text.out, HasSubstr("runs the GL reference (OpenGL 3.3 core)"));
  const CliResult r = runPhongdiff("info --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["phongdiff_version"], PHONGDIFF_VERSION);
  ASSERT_EQ(j["platforms"].size(), 2u);
  EXPECT_EQ(j["platforms"][0]["platform"], "osmesa");
  EXPECT_EQ(j["platforms"][0]["built_in"], gl_reference::osmesaBuiltIn());
  EXPECT_EQ(j["default_platform"], gl_reference::osmesaBuiltIn() ? "osmesa" : "egl");
  const json& egl = j["platforms"][1];
  EXPECT_EQ(egl["platform"], "egl");
  bool software = false;
  for (const json& d : egl["devices"])
    if (d["detail"].get<std::string>().find("EGL_MESA_device_software") != std::string::npos) {
      software = true;
      EXPECT_EQ(d["runs_reference"], true);
      EXPECT_THAT(d["gl_renderer"].get<std::string>(), testing::StartsWith("llvmpipe"));
      EXPECT_FALSE(d["gl_vendor"].get<std::string>().empty());
      EXPECT_THAT(d["gl_version"].get<std::string>(), HasSubstr("Core Profile"));
    }
  EXPECT_TRUE(software) << r.out;
}

// The same render through OSMesa and through EGL: the same file, byte for byte (EXR: the
// colour and the triangle ids).
TEST(CliGlPlatform, EglRenderIsOsmesasRenderByteForByte) {
  if (!gl_reference::osmesaBuiltIn()) GTEST_SKIP() << "built without OSMesa";
  TempDir dir;
  for (const char* platform : {"osmesa", "egl"}) {
    const CliResult r = runPhongdiff("render '" + kSphere + "' --renderer gl --gl-platform " +
                                     platform + " --size 96x72 -o '" +
                                     (dir / (std::string(platform) + ".exr")).string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  const std::string a = slurp(dir / "osmesa.exr"), b = slurp(dir / "egl.exr");
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == b);
}

// On EGL the process never opens libOSMesa; a build without OSMesa runs its GL reference
// on EGL by default and opens no libOSMesa either.
TEST(CliGlPlatform, EglLoadsNoOsmesa) {
  TempDir dir;
  std::vector<std::string> platforms = {" --gl-platform egl"};
  if (!gl_reference::osmesaBuiltIn()) platforms.push_back("");  // the default: auto
  for (const std::string& platform : platforms) {
    const CliResult r = runPhongdiff(
        "render --renderer gl" + platform + " --size 32x32 -o '" + (dir / "a.png").string() + "'",
        "LD_DEBUG=libs");
    ASSERT_EQ(r.exitCode, 0) << r.err.substr(r.err.size() > 2000 ? r.err.size() - 2000 : 0);
    EXPECT_THAT(r.err, HasSubstr("libEGL_mesa.so")) << "platform:" << platform;
    EXPECT_THAT(r.err, Not(HasSubstr("libOSMesa"))) << "platform:" << platform;
  }
}

TEST(CliGlPlatform, CheckCompareAndAccuracyRecordThePlatform) {
  TempDir dir;
  const std::string common = " --size 64x48 --gl-platform egl --gl-device software";
  CliResult r =
      runPhongdiff("check '" + kSphere + "' --out '" + (dir / "check").string() + "'" + common);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json gl = readJson(dir / "check" / "metrics.json")["renderers"]["gl"];
  EXPECT_EQ(gl["gl_platform"], "egl");
  EXPECT_EQ(gl["gl_device"], "software");
  EXPECT_EQ(gl["description"],
            gl["gl_renderer"].get<std::string>() + " / " + gl["gl_version"].get<std::string>());
  EXPECT_THAT(slurp(dir / "check" / "report.html"), HasSubstr("on egl, device software"));
  // check's line for the worst pixel repeats the platform, so that explain draws the same.
  EXPECT_THAT(r.out, HasSubstr("--gl-platform egl --gl-device software"));
  r = runPhongdiff("compare '" + (dir / "check" / "software.exr").string() + "' --scene '" +
                   kSphere + "' --json '" + (dir / "c.json").string() + "'" + common);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(readJson(dir / "c.json")["reference"]["gl_platform"], "egl");
  r = runPhongdiff("accuracy '" + kSphere + "' --json '" + (dir / "a.json").string() + "'" +
                   common);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(readJson(dir / "a.json")["sphere"]["gl_platform"], "egl");
}

// explain's GL values say where they were drawn, as the other outputs do; the values are
// the same on both platforms (PlatformIdentity), so only the provenance differs.
TEST(CliGlPlatform, ExplainRecordsThePlatform) {
  TempDir dir;
  const CliResult r = runPhongdiff("explain '" + kSphere +
                                   "' --pixel 48,36 --size 96x72 --gl-platform egl --json '" +
                                   (dir / "e.json").string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("on egl, device software"));
  const json gl = readJson(dir / "e.json")["renderers"]["gl"];
  EXPECT_EQ(gl["gl_platform"], "egl");
  EXPECT_EQ(gl["gl_device"], "software");
  EXPECT_THAT(gl["description"].get<std::string>(), testing::StartsWith("llvmpipe"));
  EXPECT_EQ(gl["covered"], true);
  EXPECT_EQ(readJson(dir / "e.json")["renderers"]["software"].count("gl_platform"), 0u);
}

TEST(CliGlPlatform, RegressRecordsThePlatformInResultsAndGoldens) {
  TempDir dir;
  dir.write("suite.json", R"({"name": "s", "goldens": "goldens", "cases": [
      {"name": "ball", "scene": ")" +
                              kSphere + R"(", "renderer": "gl", "size": "48x48",
       "tolerance": "piglit"}]})");
  const CliResult r = runPhongdiff("regress '" + (dir / "suite.json").string() + "' --out '" +
                                   (dir / "out").string() + "' --update-missing --gl-platform egl");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json meta = readJson(dir / "goldens" / "ball.gl.json");
  EXPECT_EQ(meta["gl_platform"], "egl");
  const json c = readJson(dir / "out" / "results.json")["cases"][0];
  EXPECT_EQ(c["gl_platform"], "egl");
  EXPECT_EQ(c["golden"]["gl_platform"], "egl");
  EXPECT_THAT(slurp(dir / "out" / "report.html"), HasSubstr("rendered: llvmpipe"));
}

// Each fault: exit 3 (the GL reference cannot run here) or 2 (a bad word), one line.
TEST(CliGlPlatform, FaultsAreOneLineWithTheirExitCode) {
  TempDir dir;
  const std::string render = "render --renderer gl -o '" + (dir / "x.png").string() + "' ";
  struct Fault {
    std::string args, env;
    int code;
    std::string says;
  };
  const std::vector<Fault> faults = {
      {"--gl-platform egl", "PHONGDIFF_EGL_LIBRARY=libEGL-not-here.so.1", 3,
       "GL reference unavailable: cannot load libEGL-not-here.so.1"},
      {"--gl-platform egl --gl-device 7", "", 3, "EGL device 7 requested, but EGL lists"},
      {"--gl-platform egl", "MESA_GL_VERSION_OVERRIDE=3.2", 3,
       "cannot make an OpenGL 3.3 core context"},
      {"--gl-platform vulkan", "", 2, "--gl-platform: expected osmesa, egl or auto, got 'vulkan'"},
      {"--gl-platform egl --gl-device gpu", "", 2, "--gl-device: expected a device index"},
      {"", "PHONGDIFF_GL_PLATFORM=metal", 2, "PHONGDIFF_GL_PLATFORM: expected osmesa, egl or auto"},
  };
  for (const Fault& f : faults) {
    const CliResult r = runPhongdiff(render + f.args, f.env);
    EXPECT_EQ(r.exitCode, f.code) << f.args << " " << f.env << ": " << r.err;
    EXPECT_EQ(r.errLines(), 1) << r.err;
    EXPECT_THAT(r.err, HasSubstr(f.says));
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
  if (!gl_reference::osmesaBuiltIn()) {
    const CliResult r = runPhongdiff(render + "--gl-platform osmesa");
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_THAT(r.err, HasSubstr("osmesa was not built into this phongdiff"));
  }
}

}  // namespace
}  // namespace phongdiff::test
