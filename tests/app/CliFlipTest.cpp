// ꟻLIP on the command line (docs/flip.md): compare --flip and its outputs, the limits as
// checks, check and regress with ꟻLIP, and bad option values (one line, exit 2).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

#include "CliRun.hpp"
#include "compare/TestImages.hpp"
#include "phongdiff/compare/ImageIO.hpp"

namespace phongdiff::test {
namespace {

using compare::test::grey;

using ::testing::HasSubstr;

std::string q(const std::string& path) {
  return "'" + path + "' ";
}

// a.png grey 64, b.png the same with a bright 4x4 square; the EXR twins hold the same values.
struct Pair {
  TempDir dir;
  std::string a = dir.file("a.png"), b = dir.file("b.png");
  std::string aExr = dir.file("a.exr"), bExr = dir.file("b.exr");
  Pair() {
    const core::Image base = grey(32, 24, 64 / 255.0f);
    core::Image square = base;
    for (int y = 8; y < 12; ++y)
      for (int x = 8; x < 12; ++x) square.pixel(x, y)[0] = 1.0f;
    compare::writeImage(a, base);
    compare::writeImage(b, square);
    compare::writeImage(aExr, base);
    compare::writeImage(bExr, square);
  }
  nlohmann::json flipJson(const std::string& images, const std::string& options) const {
    const std::string json = dir.file("m.json");
    const CliResult r = runPhongdiff("compare " + images + "--json " + q(json) + options);
    EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
    std::ifstream in(json);
    return nlohmann::json::parse(in)["flip"];
  }
};

TEST(CliFlip, CompareWritesTheFiguresTheMapAndTheValues) {
  const Pair p;
  const std::string map = p.dir.file("flip.png"), values = p.dir.file("flip.exr");
  const CliResult r = runPhongdiff("compare " + q(p.a) + q(p.b) + "--flip --flip-map " + q(map) +
                                   "--flip-values " + q(values));
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("ꟻLIP (ldr, 67.02 ppd): mean "));
  const core::Image v = compare::readImage(values);
  EXPECT_EQ(v.width, 32);
  EXPECT_GT(v.pixel(9, 9)[0], 0.3f);    // in the square
  EXPECT_EQ(v.pixel(31, 23)[0], 0.0f);  // beyond the filters' reach of it
  const core::Image picture = compare::readImage(map);
  EXPECT_GT(picture.width, 32);  // the map and its scale bar
  const nlohmann::json j = p.flipJson(q(p.a) + q(p.b), "--flip");
  EXPECT_EQ(j["mode"], "ldr");
  for (const char* key :
       {"ppd", "mean", "weighted_median", "weighted_q1", "weighted_q3", "min", "max"})
    EXPECT_TRUE(j[key].is_number()) << key;
  EXPECT_EQ(j["histogram"].size(), 100u);
  EXPECT_FALSE(j.contains("exposures"));
}

TEST(CliFlip, ModeFollowsTheFilesUnlessForced) {
  const Pair p;
  const nlohmann::json hdr = p.flipJson(q(p.aExr) + q(p.bExr), "--flip");
  EXPECT_EQ(hdr["mode"], "hdr");
  EXPECT_EQ(hdr["exposures"]["count"], 2);  // a flat reference: start = stop
  EXPECT_EQ(p.flipJson(q(p.aExr) + q(p.bExr), "--flip ldr")["mode"], "ldr");
  EXPECT_EQ(p.flipJson(q(p.aExr) + q(p.bExr), "--flip=ldr")["mode"], "ldr");
  // The PNGs are sRGB, the EXRs linear: the same numbers are different colours.
  EXPECT_NE(p.flipJson(q(p.a) + q(p.b), "--flip")["mean"],
            p.flipJson(q(p.aExr) + q(p.bExr), "--flip=ldr")["mean"]);
}

TEST(CliFlip, PixelsPerDegreeFromAValueOrTheViewing) {
  const Pair p;
  const double near = p.flipJson(q(p.a) + q(p.b), "--ppd 20")["ppd"];
  EXPECT_NEAR(near, 20.0, 1e-6);
  // 1 m from a 0.5 m wide display of 1920 pixels: 1920 / 0.5 x pi / 180 = 67.02 ppd.
  const double viewing = p.flipJson(q(p.a) + q(p.b), "--viewing 1,0.5,1920")["ppd"];
  EXPECT_NEAR(viewing, 67.0206, 1e-3);
}

TEST(CliFlip, LimitsAreChecksLikeTheOthers) {
  const Pair p;
  const CliResult pass = runPhongdiff("compare " + q(p.a) + q(p.b) + "--max-flip-max 1");
  EXPECT_EQ(pass.exitCode, 0) << pass.out << pass.err;
  EXPECT_THAT(pass.out, HasSubstr("ꟻLIP max "));
  const CliResult fail = runPhongdiff("compare " + q(p.a) + q(p.b) + "--max-flip-mean 0.0001");
  EXPECT_EQ(fail.exitCode, 1) << fail.out << fail.err;
  EXPECT_THAT(fail.out, HasSubstr("FAIL (custom): ꟻLIP mean "));
}

TEST(CliFlip, BadValuesAreOneLineAndExit2) {
  const Pair p;
  TempDir other;
  const std::string small = other.file("small.png");
  compare::writeImage(small, grey(8, 8, 0.5f));
  core::Image nan = grey(32, 24, 0.5f);
  nan.pixel(3, 4)[1] = std::numeric_limits<float>::quiet_NaN();
  const std::string nanExr = other.file("nan.exr");
  compare::writeImage(nanExr, nan);
  const std::string ab = q(p.a) + q(p.b);
  const std::pair<std::string, std::string> cases[] = {
      {ab + "--flip --ppd 0",
       "--ppd: expected a finite number of pixels per degree in [1.75, 1000], got '0'"},
      {ab + "--ppd nan",
       "--ppd: expected a finite number of pixels per degree in [1.75, 1000], got 'nan'"},
      {ab + "--viewing 0.7,0.7", "--viewing: expected DISTANCE_M,WIDTH_M,WIDTH_PX"},
      {ab + "--viewing 0.001,1,10",
       "--viewing: expected viewing conditions giving pixels per degree"},
      {ab + "--ppd 60 --viewing 0.7,0.7,3840", "--ppd and --viewing: expected one of them"},
      {ab + "--flip hdrr", "--flip: expected ldr, hdr or no value, got 'hdrr'"},
      {ab + "--flip-tonemapper filmic", "--flip-tonemapper: expected aces, hable or reinhard"},
      {ab + "--max-flip-mean 2", "expected a finite number in [0, 1], got '2'"},
      {ab + "--flip-values " + q(other.file("v.png")), "v.png"},
      {q(p.a) + q(small) + "--flip", "image sizes differ: 32x24 vs 8x8"},
      {q(p.aExr) + q(nanExr) + "--flip",
       "nan.exr: 1 non-finite pixel (the first at x 3, y 4); ꟻLIP needs finite values"},
  };
  for (const auto& [args, message] : cases) {
    const CliResult r = runPhongdiff("compare " + args);
    EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.out << r.err;
    EXPECT_EQ(r.errLines(), 1) << args << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(message)) << args;
    EXPECT_EQ(r.err.find("nan mean"), std::string::npos);
  }
  // The NaN image without ꟻLIP is compared as before: counted as non-finite, exit 1.
  EXPECT_EQ(runPhongdiff("compare " + q(p.aExr) + q(nanExr)).exitCode, 1);
}

// check: the GL image is the reference; the map is flip.png in the output directory and the
// report shows it beside the heatmap.
TEST(CliFlip, CheckWritesTheMapAndTheReportShowsIt) {
  TempDir dir;
  const std::string out = dir.file("check");
  const CliResult r = runPhongdiff("check --size 64x48 --flip --out " + q(out));
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("ꟻLIP (hdr aces, "));
  EXPECT_TRUE(std::filesystem::exists(out + "/flip.png"));
  const std::string report = slurp(out + "/report.html");
  EXPECT_THAT(report, HasSubstr("<figure class=\"flip-map\"><img src=\"flip.png\""));
  std::ifstream in(out + "/metrics.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["metrics"]["flip"]["mode"], "hdr");
}

TEST(CliFlip, CompareOutPutsTheMapInTheSet) {
  const Pair p;
  const std::string out = p.dir.file("set");
  const CliResult r = runPhongdiff("compare " + q(p.a) + q(p.b) + "--flip --out " + q(out));
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_TRUE(std::filesystem::exists(out + "/flip.png"));
  EXPECT_THAT(slurp(out + "/report.html"), HasSubstr("<caption>&#xA7FB;LIP</caption>"));
  // Without --flip there is no map and no table.
  const std::string plain = p.dir.file("plain");
  ASSERT_EQ(runPhongdiff("compare " + q(p.a) + q(p.b) + "--out " + q(plain)).exitCode, 0);
  EXPECT_FALSE(std::filesystem::exists(plain + "/flip.png"));
  EXPECT_EQ(slurp(plain + "/report.html").find("LIP</caption>"), std::string::npos);
}

}  // namespace
}  // namespace phongdiff::test

namespace phongdiff::test {
namespace {

// A suite whose case limits ꟻLIP: regress computes it against the golden, checks it, maps it.
TEST(CliFlip, RegressChecksTheSuitesFlipLimits) {
  TempDir dir;
  const std::string scene = std::string(PHONGDIFF_SOURCE_DIR) + "/data/scenes/sphere.json";
  const std::string suite =
      dir.write("suite.json", R"({"name": "t", "goldens": "goldens", "cases": [
        {"name": "sphere", "scene": ")" +
                                  scene + R"(", "size": "32x32",
         "tolerance": {"max_flip_mean": 0.01, "max_flip_max": 0.5}}]})");
  const std::string out = dir.file("out");
  ASSERT_EQ(runPhongdiff("regress " + q(suite) + "--out " + q(out) + "--update-missing").exitCode,
            0);
  const CliResult r = runPhongdiff("regress " + q(suite) + "--out " + q(out));
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(out + "/results.json"));
  const nlohmann::json& c = j["cases"][0];
  EXPECT_EQ(c["metrics"]["flip"]["mean"], 0.0);  // the golden is this very render
  EXPECT_EQ(c["images"]["flip"], "sphere.flip.png");
  EXPECT_TRUE(std::filesystem::exists(out + "/sphere.flip.png"));
  bool checked = false;
  for (const auto& k : c["verdict"]["checks"]) checked |= k["name"] == "max_flip_mean";
  EXPECT_TRUE(checked);
  // A suite's ꟻLIP limit outside [0, 1] is refused with its place.
  const std::string bad =
      dir.write("bad.json", R"({"name": "t", "goldens": "g", "cases": [{"name": "s", "scene": ")" +
                                scene + R"(", "tolerance": {"max_flip_max": -1}}]})");
  const CliResult refused = runPhongdiff("regress " + q(bad) + "--out " + q(dir.file("o2")));
  EXPECT_EQ(refused.exitCode, 2);
  EXPECT_THAT(refused.err, HasSubstr("max_flip_max: expected a finite number in [0, 1], got -1"));
}

}  // namespace
}  // namespace phongdiff::test
