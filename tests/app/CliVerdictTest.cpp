// The verdict on the command line (docs/verdicts.md): the exit code of compare and check
// follows the tolerance options and presets; bad tolerance options exit 2; the JSON
// carries the verdict and the tolerance. The images are PNGs the tests write, with
// values k / 255 so that PNG holds them exactly.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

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

// a.png: 10x10 grey 64; off.png: the same with `count` pixels of row 0 at 64 + `steps`
// in R (8-bit steps).
struct TwoPngs {
  TempDir dir;
  std::string a = dir.file("a.png"), off = dir.file("off.png");
  explicit TwoPngs(int count = 3, int steps = 127) {
    const core::Image base = grey(10, 10, 64 / 255.0f);
    core::Image b = base;
    for (int x = 0; x < count; ++x) b.pixel(x, 0)[0] = (64 + steps) / 255.0f;
    compare::writeImage(a, base);
    compare::writeImage(off, b);
  }
  CliResult compare(const std::string& options) const {
    return runPhongdiff("compare " + q(a) + q(off) + options);
  }
};

TEST(CliVerdict, FailAndFailpercentDriveTheExitCode) {
  const TwoPngs p;  // 3% of the pixels off by 127/255
  const CliResult pass = p.compare("--fail 0.1 --failpercent 5");
  EXPECT_EQ(pass.exitCode, 0) << pass.out << pass.err;
  EXPECT_THAT(pass.out, HasSubstr("PASS (custom): 3% of pixels above 0.1 <= 5%")) << pass.out;
  EXPECT_THAT(pass.out, HasSubstr("could be tightened to: failpercent 3%")) << pass.out;
  const CliResult fail = p.compare("--fail 0.1 --failpercent 2");
  EXPECT_EQ(fail.exitCode, 1) << fail.out << fail.err;
  EXPECT_THAT(fail.out, HasSubstr("FAIL (custom): 3% of pixels above 0.1 > 2%")) << fail.out;
  // 127/255 is not above 0.5: no pixel fails.
  EXPECT_EQ(p.compare("--fail 0.5").exitCode, 0);
  EXPECT_EQ(p.compare("--hardfail 0.49").exitCode, 1);
  EXPECT_EQ(p.compare("--hardfail 0.5").exitCode, 0);
}

TEST(CliVerdict, PiglitPresetPassesTwoEightBitStepsAndFailsThree) {
  const CliResult two = TwoPngs(1, 2).compare("--tolerance piglit");
  EXPECT_EQ(two.exitCode, 0) << two.out << two.err;
  EXPECT_THAT(two.out, HasSubstr("PASS (piglit)")) << two.out;
  const CliResult three = TwoPngs(1, 3).compare("--tolerance piglit");
  EXPECT_EQ(three.exitCode, 1) << three.out << three.err;
  EXPECT_THAT(three.out,
              HasSubstr("FAIL (piglit): 1% of pixels above 0.0117 > 0%; max error 0.0118 > "
                        "0.0117 (hardfail)"))
      << three.out;
}

TEST(CliVerdict, OptionsOverrideThePresetsFields) {
  const TwoPngs p;
  EXPECT_EQ(p.compare("--tolerance blender").exitCode, 1);  // 3% > 1%
  EXPECT_EQ(p.compare("--tolerance blender --failpercent 3").exitCode, 0);
  EXPECT_EQ(p.compare("--tolerance exact").exitCode, 1);
  EXPECT_EQ(TwoPngs(0).compare("--tolerance exact").exitCode, 0);
}

TEST(CliVerdict, WarnExitsZeroAndSaysWarn) {
  const CliResult r = TwoPngs().compare("--warn 0.1 --warnpercent 1");
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("WARN (custom): 3% of pixels above 0.1 > 1% (warn)")) << r.out;
}

TEST(CliVerdict, MaxBadPixelsCountsPixelsAboveTheBadThreshold) {
  const TwoPngs p;
  EXPECT_EQ(p.compare("--max-bad-pixels 3 --bad-threshold 0.25").exitCode, 0);
  EXPECT_EQ(p.compare("--max-bad-pixels 2 --bad-threshold 0.25").exitCode, 1);
}

TEST(CliVerdict, PositionRadiusAcceptsAOnePixelShift) {
  TempDir d;
  core::Image a = grey(10, 10, 0.0f), b = grey(10, 10, 0.0f);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x)
      for (int c = 0; c < 3; ++c) {
        a.pixel(x, y)[c] = x >= 5 ? 1.0f : 0.0f;
        b.pixel(x, y)[c] = x >= 6 ? 1.0f : 0.0f;
      }
  compare::writeImage(d.file("a.png"), a);
  compare::writeImage(d.file("b.png"), b);
  const std::string ab = "compare " + q(d.file("a.png")) + q(d.file("b.png"));
  EXPECT_EQ(runPhongdiff(ab + "--position-radius 1 --position-threshold 0.05").exitCode, 0);
  const CliResult r0 = runPhongdiff(ab + "--position-radius 0 --position-threshold 0.05");
  EXPECT_EQ(r0.exitCode, 1);
  EXPECT_THAT(r0.out, HasSubstr("10 pixels without a match within 0 px")) << r0.out;
  EXPECT_EQ(runPhongdiff(ab + "--tolerance deqp").exitCode, 0);
}

TEST(CliVerdict, JsonCarriesTheVerdictAndTheTolerance) {
  const TwoPngs p;
  const std::string json = p.dir.file("m.json");
  ASSERT_EQ(p.compare("--tolerance piglit --min-psnr 10 --json " + q(json)).exitCode, 1);
  const auto j = nlohmann::json::parse(std::ifstream(json));
  EXPECT_FALSE(j.at("pass").get<bool>());
  EXPECT_EQ(j.at("tolerance").at("preset"), "piglit");
  EXPECT_EQ(j.at("tolerance").at("min_psnr_db"), 10.0);
  EXPECT_EQ(j.at("tolerance").at("fail"), 3.0 / 256.0);
  const auto& v = j.at("verdict");
  EXPECT_EQ(v.at("outcome"), "FAIL");
  ASSERT_EQ(v.at("checks").size(), 4u);  // non_finite, failpercent, hardfail, min_psnr_db
  EXPECT_EQ(v.at("checks")[1].at("name"), "failpercent");
  EXPECT_EQ(v.at("checks")[1].at("value"), 3.0);
  EXPECT_EQ(v.at("checks")[1].at("pass"), false);
  EXPECT_EQ(v.at("tightest").at("failpercent"), 3.0);
  EXPECT_NEAR(v.at("tightest").at("hardfail").get<double>(), 127.0 / 255.0, 1e-6);
}

TEST(CliVerdict, BadToleranceOptionsExitTwoNamingTheOption) {
  const TwoPngs p;
  for (const std::string opt :
       {"--tolerance nope", "--failpercent 101", "--fail nan", "--hardfail -1", "--warn inf",
        "--warnpercent -1", "--position-radius 17", "--position-threshold nan",
        "--max-bad-pixels -1", "--bad-threshold -0.5", "--min-psnr -1"}) {
    const CliResult r = p.compare(opt);
    EXPECT_EQ(r.exitCode, 2) << opt << ": " << r.out << r.err;
    EXPECT_EQ(r.errLines(), 1) << opt << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr(opt.substr(0, opt.find(' ')))) << r.err;
  }
  EXPECT_THAT(p.compare("--tolerance nope").err,
              HasSubstr("--tolerance: expected exact, piglit, blender or deqp, got 'nope'"));
}

TEST(CliVerdict, CheckDefaultsApplyWithoutAPresetAndAPresetReplacesThem) {
  TempDir d;
  const CliResult plain = runPhongdiff("check --size 16x16 --out " + q(d.file("o")));
  ASSERT_EQ(plain.exitCode, 0) << plain.out << plain.err;
  auto j = nlohmann::json::parse(std::ifstream(d.file("o") + "/metrics.json"));
  EXPECT_EQ(j.at("tolerance").at("min_psnr_db"), 50.0);
  EXPECT_EQ(j.at("tolerance").at("max_coverage_mismatch"), 0.001);
  EXPECT_EQ(j.at("verdict").at("outcome"), "PASS");
  EXPECT_TRUE(j.at("pass").get<bool>());
  EXPECT_THAT(plain.out, HasSubstr("  PASS -> ")) << plain.out;

  const CliResult blender =
      runPhongdiff("check --size 16x16 --tolerance blender --out " + q(d.file("o")));
  j = nlohmann::json::parse(std::ifstream(d.file("o") + "/metrics.json"));
  EXPECT_TRUE(j.at("tolerance").at("min_psnr_db").is_null());
  EXPECT_EQ(j.at("tolerance").at("fail"), 0.016);
  EXPECT_EQ(blender.exitCode, j.at("verdict").at("outcome") == "FAIL" ? 1 : 0);
}

TEST(CliEnumOptions, AWrongWordNamesTheWordsExpected) {
  TempDir d;
  for (const auto& [opt, expected] : std::vector<std::pair<std::string, std::string>>{
           {"--shader toon", "--shader: expected gouraud, phong or flat, got 'toon'"},
           {"--shader 1", "--shader: expected gouraud, phong or flat, got '1'"},
           {"--interp cubic", "--interp: expected perspective or affine, got 'cubic'"},
           {"--visibility raytrace", "--visibility: expected zbuffer or painter, got 'raytrace'"},
           {"--planes exact", "--planes: expected llvmpipe or precise, got 'exact'"},
           {"--coordinates polar", "--coordinates: expected world, eye or lookat, got 'polar'"},
           {"--glsl-pow fast", "--glsl-pow: expected builtin or accurate, got 'fast'"}}) {
    const CliResult r = runPhongdiff("render --size 8x8 " + opt + " -o " + q(d.file("o.png")));
    EXPECT_EQ(r.exitCode, 2) << opt;
    EXPECT_EQ(r.errLines(), 1) << r.err;
    EXPECT_THAT(r.err, HasSubstr(expected)) << r.err;
  }
  EXPECT_TRUE(d.entries().empty());
}

TEST(CliEnumOptions, EveryWordSelectsItsValue) {
  TempDir d;
  // The three shadings of the default scene differ from one another.
  for (const char* shader : {"flat", "gouraud", "phong"})
    ASSERT_EQ(runPhongdiff("render --size 24x24 --shader " + std::string(shader) + " -o " +
                           q(d.file(std::string(shader) + ".png")))
                  .exitCode,
              0);
  EXPECT_EQ(runPhongdiff("compare " + q(d.file("flat.png")) + q(d.file("gouraud.png")) +
                         "--tolerance exact")
                .exitCode,
            1);
  EXPECT_EQ(runPhongdiff("compare " + q(d.file("flat.png")) + q(d.file("phong.png")) +
                         "--tolerance exact")
                .exitCode,
            1);
  EXPECT_EQ(runPhongdiff("compare " + q(d.file("gouraud.png")) + q(d.file("phong.png")) +
                         "--tolerance exact")
                .exitCode,
            1);
  for (const std::string opt : {"--interp affine", "--visibility painter", "--planes precise",
                                "--coordinates world", "--coordinates eye", "--glsl-pow accurate"})
    EXPECT_EQ(runPhongdiff("render --size 8x8 " + opt + " -o " + q(d.file("o.png"))).exitCode, 0)
        << opt;
}

TEST(CliCompareOptions, MaskedPixelsPassAFailingComparison) {
  const TwoPngs p;  // the 3 differing pixels are (0..2, 0)
  core::Image mask = grey(10, 10, 0.0f);
  for (int x = 0; x < 3; ++x) mask.pixel(x, 0)[0] = 1.0f;
  const std::string m = p.dir.file("mask.png");
  compare::writeImage(m, mask);
  const std::string json = p.dir.file("m.json");
  EXPECT_EQ(p.compare("--hardfail 0").exitCode, 1);
  const CliResult r = p.compare("--hardfail 0 --mask " + q(m) + "--json " + q(json));
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  const auto j = nlohmann::json::parse(std::ifstream(json));
  EXPECT_EQ(j.at("masked_pixels").get<long>(), 3);
  EXPECT_EQ(j.at("max_abs_error").get<double>(), 0.0);
  // A mask of another size is bad input.
  const std::string small = p.dir.file("small.png");
  compare::writeImage(small, grey(4, 4, 0.0f));
  EXPECT_EQ(p.compare("--mask " + q(small)).exitCode, 2);
}

TEST(CliCompareOptions, OverThresholdCountsThePixelsAboveIt) {
  const TwoPngs p(3, 10);  // 3 pixels off by 10/255 = 0.0392
  const std::string json = p.dir.file("m.json");
  ASSERT_EQ(p.compare("--over-threshold 0.04 --json " + q(json)).exitCode, 0);
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(json)).at("over_threshold_pixels").get<long>(), 0);
  ASSERT_EQ(p.compare("--over-threshold 0.039 --json " + q(json)).exitCode, 0);
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(json)).at("over_threshold_pixels").get<long>(), 3);
  EXPECT_EQ(p.compare("--over-threshold nan").exitCode, 2);
}

}  // namespace
}  // namespace phongdiff::test
