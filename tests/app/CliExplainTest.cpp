// `phongdiff explain` as a user runs it (docs/explain.md): each renderer's value is the
// pixel of the image `render` writes with the same options, bit for bit; a user's render
// without specular is recognised; bad pixels are refused; and the explain line that
// check and compare --scene print explains that very pixel.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>

#include "CliRun.hpp"
#include "phongdiff/compare/ImageIO.hpp"

namespace phongdiff::test {
namespace {
using ::testing::HasSubstr;

using nlohmann::json;

std::string q(const std::string& path) {
  return "'" + path + "' ";
}

json explainJson(const TempDir& dir, const std::string& args) {
  const std::string file = dir.file("explain.json");
  const CliResult r = runPhongdiff("explain " + args + " --json " + q(file));
  EXPECT_EQ(r.exitCode, 0) << args << "\n" << r.err;
  return json::parse(slurp(file));
}

float bitsOf(const json& v) {
  return v.get<float>();  // a float written as double reads back exactly
}

class CliExplainValues : public testing::TestWithParam<const char*> {};

TEST_P(CliExplainValues, EqualTheRenderedImagesBitForBit) {
  TempDir dir;
  const std::string common = std::string("--size 64x48 ") + GetParam();
  std::map<std::string, core::Image> images;
  for (const char* renderer : {"software", "gl", "oracle"}) {
    const std::string file = dir.file(std::string(renderer) + ".exr");
    const CliResult r =
        runPhongdiff("render " + common + " --renderer " + renderer + " -o " + q(file));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    images[renderer] = compare::readImage(file);
  }
  for (const auto& [x, y] : std::vector<std::pair<int, int>>{{20, 30}}) {
    SCOPED_TRACE("pixel " + std::to_string(x) + "," + std::to_string(y));
    const json j =
        explainJson(dir, common + " --pixel " + std::to_string(x) + "," + std::to_string(y));
    EXPECT_EQ(j["pixel"]["x"], x);
    EXPECT_EQ(j["pixel"]["y"], y);
    for (const auto& [name, image] : images) {
      const json& e = j["renderers"][name];
      const float* p = image.pixel(x, y);
      for (int c = 0; c < 4; ++c) EXPECT_EQ(bitsOf(e["value"][c]), p[c]) << name << " " << c;
      const std::int32_t id = image.primitive[static_cast<std::size_t>(y) * image.width + x];
      EXPECT_EQ(e["covered"].get<bool>(), id >= 0) << name;
      if (id >= 0) {
        EXPECT_EQ(e["triangle"].get<int>(), id) << name;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Shadings, CliExplainValues,
                         testing::Values("--shader phong", "--shader gouraud --visibility painter",
                                         "--shader flat --interp affine"));

TEST(CliExplain, JsonHasTheIssuesFieldNames) {
  TempDir dir;
  const json j = explainJson(dir, "--size 64x48 --pixel 32,24");
  ASSERT_TRUE(j.contains("pixel"));
  for (const char* r : {"software", "gl", "oracle"}) {
    const json& e = j["renderers"][r];
    for (const char* key : {"covered", "triangle", "object", "barycentrics", "depth", "position",
                            "normal", "color", "ambient", "lights", "unclamped", "value"})
      EXPECT_TRUE(e.contains(key)) << r << " " << key;
    ASSERT_TRUE(e["covered"].get<bool>()) << r;
    ASSERT_FALSE(e["lights"].empty()) << r;
    for (const char* key : {"n_dot_l", "r_dot_v", "attenuation", "diffuse", "specular"})
      EXPECT_TRUE(e["lights"][0].contains(key)) << r << " " << key;
  }
}

TEST(CliExplain, RefusesAPixelOutsideTheImage) {
  for (const char* pixel : {"64,0", "-1,3", "a,b"}) {
    const CliResult r = runPhongdiff(std::string("explain --size 64x48 --pixel ") + pixel);
    EXPECT_EQ(r.exitCode, 2) << pixel << "\n" << r.err;
    EXPECT_EQ(r.errLines(), 1) << r.err;
  }
}

TEST(CliExplain, ABackgroundPixel) {
  TempDir dir;
  const json j = explainJson(dir, "--size 64x48 --pixel 0,0");
  for (const char* r : {"software", "gl", "oracle"}) {
    EXPECT_FALSE(j["renderers"][r]["covered"].get<bool>());
    EXPECT_EQ(j["renderers"][r]["value"][3], 0.0);
  }
}

// The command a summary prints, run as printed, explains the pixel it names.
json checkExplainLine(const std::string& out, const TempDir& dir) {
  // "worst shading pixel (X, Y), error E: phongdiff explain ...", read without std::regex
  // (whose GCC 12 headers do not build under the sanitizers with -Werror).
  const std::string head = "worst shading pixel (", tool = ": phongdiff explain ";
  const std::size_t at = out.find(head);
  int x = -1, y = -1;
  const std::size_t cmd = at == std::string::npos ? at : out.find(tool, at);
  if (cmd == std::string::npos ||
      std::sscanf(out.c_str() + at + head.size(), "%d, %d)", &x, &y) != 2) {
    ADD_FAILURE() << "no explain line in\n" << out;
    return json();
  }
  const std::size_t from = cmd + tool.size();
  const json j = explainJson(dir, out.substr(from, out.find('\n', from) - from));
  EXPECT_EQ(j["pixel"]["x"], x);
  EXPECT_EQ(j["pixel"]["y"], y);
  EXPECT_TRUE(j["renderers"]["software"]["covered"].get<bool>());
  return j;
}

TEST(CliExplain, CheckPrintsTheExplainLineOfItsWorstPixel) {
  TempDir dir;
  const CliResult check =
      runPhongdiff("check --size 64x48 --shader gouraud --out " + q(dir.file("check")));
  ASSERT_EQ(check.exitCode, 0) << check.err;
  EXPECT_THAT(check.out, HasSubstr("--shader gouraud")) << check.out;
  checkExplainLine(check.out, dir);
}

// compare --scene's worst pixel against a render without specular is where the specular
// matters most; its explain line (with --image) finds the specular missing there.
TEST(CliExplain, CompareSceneExplainsAnImageWithoutSpecular) {
  TempDir dir;
  const std::string png = dir.file("nospec.png");
  ASSERT_EQ(runPhongdiff("render --size 64x48 --terms ambient,diffuse -o " + q(png)).exitCode, 0);
  const CliResult compare = runPhongdiff("compare " + q(png) + " --scene default");
  ASSERT_EQ(compare.exitCode, 0) << compare.err;
  const json j = checkExplainLine(compare.out, dir);
  ASSERT_FALSE(j["image"].is_null()) << compare.out;
  EXPECT_TRUE(j["image"]["equal_to"].empty());
  EXPECT_EQ(j["image"]["closest"]["without"], "specular");
  EXPECT_LE(j["image"]["closest"]["distance"].get<double>(), 1.0 / 255.0);
}

}  // namespace
}  // namespace phongdiff::test
