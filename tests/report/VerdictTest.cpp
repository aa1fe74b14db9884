// judge(): every check on hand-built images whose figures are worked out by hand, the
// outcome (pass, warn, fail), the tightest tolerance and the summary lines.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "compare/TestImages.hpp"
#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/report/Verdict.hpp"

namespace phongdiff::report {
namespace {

using compare::test::grey;

// 10x10 grey 0.25 and the same with pixels (0,0), (1,0), (2,0) brighter by 0.5 in R:
// 3% of the pixels have error 0.5 (exact in float), the rest 0.
struct ThreeOff {
  core::Image a = grey(10, 10, 0.25f);
  core::Image b = a;
  explicit ThreeOff(int count = 3) {
    for (int x = 0; x < count; ++x) b.pixel(x, 0)[0] = 0.75f;
  }
  Verdict judged(const Tolerance& t) const {
    return judge(compare::compare(a, b, {t.edgeTolerancePx}), a, b, t);
  }
};

const Check& check(const Verdict& v, const std::string& name) {
  for (const Check& c : v.checks)
    if (c.name == name) return c;
  throw std::logic_error("no check " + name);
}

TEST(Verdict, FailpercentIsTheShareOfPixelsAboveFail) {
  Tolerance t;
  t.fail = 0.1;
  t.failpercent = 5;
  const Verdict v = ThreeOff().judged(t);
  EXPECT_EQ(v.outcome, Outcome::Pass);
  EXPECT_EQ(check(v, "failpercent").value, 3.0);
  EXPECT_EQ(check(v, "failpercent").limit, 5.0);
  EXPECT_EQ(check(v, "failpercent").margin(), 2.0);
  EXPECT_EQ(v.exitCode(), 0);
}

TEST(Verdict, FailsWhenMoreThanFailPercentAboveFail) {
  Tolerance t;
  t.fail = 0.1;
  t.failpercent = 2;
  const Verdict v = ThreeOff().judged(t);
  EXPECT_EQ(v.outcome, Outcome::Fail);
  EXPECT_FALSE(check(v, "failpercent").pass);
  EXPECT_EQ(check(v, "failpercent").margin(), -1.0);
  EXPECT_EQ(v.exitCode(), 1);
  EXPECT_EQ(check(v, "failpercent").text, "3% of pixels above 0.1 > 2%");
}

TEST(Verdict, PixelsAtFailAreNotAboveIt) {
  Tolerance t;
  t.fail = 0.5;  // the errors are exactly 0.5
  EXPECT_EQ(check(ThreeOff().judged(t), "failpercent").value, 0.0);
}

TEST(Verdict, HardfailFailsOnOnePixelAboveIt) {
  Tolerance t;
  t.hardfail = 0.4;
  const Verdict v = ThreeOff(1).judged(t);
  EXPECT_EQ(v.outcome, Outcome::Fail);
  EXPECT_EQ(check(v, "hardfail").value, 0.5);
  EXPECT_EQ(check(v, "hardfail").text, "max error 0.5 > 0.4 (hardfail)");
  t.hardfail = 0.5;
  EXPECT_EQ(ThreeOff(1).judged(t).outcome, Outcome::Pass);
}

TEST(Verdict, WarnGivesWarnAndExitZero) {
  Tolerance t;
  t.fail = 0.1;
  t.failpercent = 10;
  t.warn = 0.1;
  t.warnpercent = 1;
  const Verdict v = ThreeOff().judged(t);
  EXPECT_EQ(v.outcome, Outcome::Warn);
  EXPECT_EQ(v.exitCode(), 0);
  EXPECT_TRUE(check(v, "warnpercent").warnOnly);
  EXPECT_FALSE(check(v, "warnpercent").pass);
  EXPECT_EQ(v.summaryLines().at(0), "  WARN (custom): 3% of pixels above 0.1 > 1% (warn)");
  EXPECT_EQ(v.toJson()["outcome"], "WARN");
}

TEST(Verdict, FailOutranksWarn) {
  Tolerance t;
  t.fail = 0.1;
  t.warn = 0.1;
  const Verdict v = ThreeOff().judged(t);
  EXPECT_EQ(v.outcome, Outcome::Fail);
  EXPECT_EQ(v.summaryLines().at(0), "  FAIL (custom): 3% of pixels above 0.1 > 0%");
}

TEST(Verdict, MaxBadPixelsCountsPixelsAboveBadThreshold) {
  Tolerance t;
  t.maxBadPixels = 3;
  t.badThreshold = 0.25;
  Verdict v = ThreeOff().judged(t);
  EXPECT_EQ(v.outcome, Outcome::Pass);
  EXPECT_EQ(check(v, "max_bad_pixels").value, 3.0);
  t.maxBadPixels = 2;
  v = ThreeOff().judged(t);
  EXPECT_EQ(v.outcome, Outcome::Fail);
  EXPECT_EQ(check(v, "max_bad_pixels").text, "3 pixels above 0.25 > 2");
  t.badThreshold = 0.5;  // not above
  EXPECT_EQ(ThreeOff().judged(t).outcome, Outcome::Pass);
}

// A vertical step from 0 to 1 at x = 5 in a and at x = 6 in b: column 5 differs by 1, but
// each of its pixels has a match one pixel to the side, both ways.
struct ShiftedStep {
  core::Image a = grey(10, 10, 0.0f);
  core::Image b = grey(10, 10, 0.0f);
  ShiftedStep() {
    for (int y = 0; y < 10; ++y)
      for (int x = 0; x < 10; ++x)
        for (int c = 0; c < 3; ++c) {
          a.pixel(x, y)[c] = x >= 5 ? 1.0f : 0.0f;
          b.pixel(x, y)[c] = x >= 6 ? 1.0f : 0.0f;
        }
  }
  Verdict judged(int radius, double threshold = 0.05) const {
    Tolerance t;
    t.positionRadius = radius;
    t.positionThreshold = threshold;
    return judge(compare::compare(a, b), a, b, t);
  }
};

TEST(Verdict, ImageShiftedByOnePixelPassesWithRadiusOne) {
  const Verdict v = ShiftedStep().judged(1);
  EXPECT_EQ(v.outcome, Outcome::Pass);
  EXPECT_EQ(check(v, "position_deviation").value, 0.0);
}

TEST(Verdict, ImageShiftedByOnePixelFailsWithRadiusZero) {
  const Verdict v = ShiftedStep().judged(0);
  EXPECT_EQ(v.outcome, Outcome::Fail);
  EXPECT_EQ(check(v, "position_deviation").value, 10.0);  // column 5
  EXPECT_EQ(check(v, "position_deviation").text,
            "10 pixels without a match within 0 px and 0.05 > 0");
}

TEST(Verdict, PositionThresholdBoundsEveryChannel) {
  // Radius 0, the step of 1 is within a threshold of 1 (dEQP: |a - b| <= threshold).
  EXPECT_EQ(ShiftedStep().judged(0, 1.0).outcome, Outcome::Pass);
  EXPECT_EQ(check(ShiftedStep().judged(0, 0.999), "position_deviation").value, 10.0);
}

TEST(Verdict, PositionDeviationChecksBothWays) {
  // b has an isolated bright pixel: a's pixel there finds a dark neighbour in b, but b's
  // bright pixel finds no bright pixel in a.
  ShiftedStep s;
  s.a = grey(10, 10, 0.0f);
  s.b = grey(10, 10, 0.0f);
  s.b.pixel(2, 2)[1] = 1.0f;
  EXPECT_EQ(check(s.judged(1), "position_deviation").value, 1.0);
}

TEST(Verdict, TightestPositionRadiusIsTheSmallestThatPasses) {
  EXPECT_EQ(ShiftedStep().judged(3).tightest["position_radius"], 1);
  // A failing radius stays as set.
  EXPECT_EQ(ShiftedStep().judged(0).tightest["position_radius"], 0);
}

TEST(Verdict, NonFinitePixelAlwaysFails) {
  ThreeOff s(0);
  s.a.pixel(4, 4)[2] = std::numeric_limits<float>::quiet_NaN();
  const Verdict v = s.judged(Tolerance{});
  EXPECT_EQ(v.outcome, Outcome::Fail);
  EXPECT_EQ(check(v, "non_finite").value, 1.0);
  EXPECT_EQ(v.summaryLines().at(0), "  FAIL (custom): 1 non-finite pixels");
}

TEST(Verdict, NoLimitsPassesAndSaysSo) {
  const Verdict v = ThreeOff().judged(Tolerance{});
  EXPECT_EQ(v.outcome, Outcome::Pass);
  ASSERT_EQ(v.checks.size(), 1u);
  EXPECT_EQ(v.summaryLines(), std::vector<std::string>{"  PASS (custom): no non-finite pixels"});
}

TEST(Verdict, MinPsnrComparesThePooledPsnr) {
  // MSE = 3 * 0.5^2 / (100 pixels * 3 channels) = 0.0025: PSNR = 10 log10(400).
  const double psnr = 10 * std::log10(400.0);
  Tolerance t;
  t.minPsnrDb = 26.0;
  Verdict v = ThreeOff().judged(t);
  EXPECT_EQ(v.outcome, Outcome::Pass);
  EXPECT_NEAR(check(v, "min_psnr_db").value, psnr, 1e-9);
  EXPECT_NEAR(check(v, "min_psnr_db").margin(), psnr - 26.0, 1e-9);
  t.minPsnrDb = 26.1;
  v = ThreeOff().judged(t);
  EXPECT_EQ(v.outcome, Outcome::Fail);
  EXPECT_EQ(check(v, "min_psnr_db").text, "PSNR 26 dB < 26.1 dB");
}

TEST(Verdict, EqualColoursMeetAnyPsnrAndWriteNull) {
  Tolerance t;
  t.minPsnrDb = 1000;
  const Verdict v = ThreeOff(0).judged(t);
  EXPECT_EQ(v.outcome, Outcome::Pass);
  EXPECT_TRUE(std::isinf(check(v, "min_psnr_db").value));
  EXPECT_TRUE(v.toJson()["checks"][1]["value"].is_null());
  EXPECT_EQ(v.tightest["min_psnr_db"], 1000.0);  // nothing tighter to say
}

TEST(Verdict, TextsShowEnoughDigitsToTellValueFromLimit) {
  Tolerance t;
  t.maxError = 0.4999;
  t.minPsnrDb = 26.03;  // the PSNR is 26.0206
  const Verdict v = ThreeOff().judged(t);
  EXPECT_EQ(check(v, "max_error").text, "max error 0.5 > 0.4999");
  EXPECT_EQ(check(v, "min_psnr_db").text, "PSNR 26.02 dB < 26.03 dB");
  t.maxError = 0.5;
  EXPECT_EQ(check(ThreeOff().judged(t), "max_error").text, "max error 0.5 <= 0.5");
}

TEST(Verdict, MaxErrorIsTheLargestChannelError) {
  Tolerance t;
  t.maxError = 0.49;
  const Verdict v = ThreeOff().judged(t);
  EXPECT_EQ(v.outcome, Outcome::Fail);
  EXPECT_EQ(check(v, "max_error").value, 0.5);
  EXPECT_EQ(check(v, "max_error").text, "max error 0.5 > 0.49");
}

TEST(Verdict, CoverageMismatchIsAFractionOfTheLargerCoverage) {
  ThreeOff s(0);
  s.b.pixel(0, 9)[3] = 0.0f;
  s.b.pixel(1, 9)[3] = 0.0f;  // 2 of a's 100 covered pixels: 0.02
  Tolerance t;
  t.maxCoverageMismatch = 0.01;
  Verdict v = s.judged(t);
  EXPECT_EQ(v.outcome, Outcome::Fail);
  EXPECT_EQ(check(v, "max_coverage_mismatch").value, 0.02);
  EXPECT_EQ(check(v, "max_coverage_mismatch").text, "coverage mismatch 2% > 1%");
  t.maxCoverageMismatch = 0.02;
  EXPECT_EQ(s.judged(t).outcome, Outcome::Pass);
}

// Left half covered in both images; column 4, next to the silhouette, differs by 0.5.
TEST(Verdict, EdgeToleranceLeavesEdgePixelsOutOfTheCounts) {
  ThreeOff s(0);
  for (int y = 0; y < 10; ++y)
    for (int x = 5; x < 10; ++x) s.a.pixel(x, y)[3] = s.b.pixel(x, y)[3] = 0.0f;
  for (int y = 0; y < 10; ++y) s.b.pixel(4, y)[0] = 0.75f;
  Tolerance t;
  t.fail = 0.1;
  t.hardfail = 0.1;
  EXPECT_EQ(check(s.judged(t), "failpercent").value, 10.0);
  t.edgeTolerancePx = 1;  // columns 4 and 5 are edge pixels
  const Verdict v = s.judged(t);
  EXPECT_EQ(v.outcome, Outcome::Pass);
  EXPECT_EQ(check(v, "failpercent").value, 0.0);
  EXPECT_EQ(check(v, "hardfail").value, 0.0);
}

TEST(Verdict, RefusesAComparisonMadeWithAnotherEdgeTolerance) {
  const ThreeOff s;
  Tolerance t;
  t.edgeTolerancePx = 2;
  EXPECT_THROW(judge(compare::compare(s.a, s.b), s.a, s.b, t), std::invalid_argument);
  EXPECT_THROW(judge(compare::compare(s.a, s.a), s.a, grey(3, 3, 0.0f), Tolerance{}),
               std::invalid_argument);
}

TEST(Verdict, PiglitPassesTwoEightBitStepsAndFailsThree) {
  ThreeOff s(0);
  s.b.pixel(5, 5)[1] = 0.25f + 2.0f / 255.0f;
  EXPECT_EQ(s.judged(presetTolerance("piglit")).outcome, Outcome::Pass);
  s.b.pixel(5, 5)[1] = 0.25f + 3.0f / 255.0f;
  const Verdict v = s.judged(presetTolerance("piglit"));
  EXPECT_EQ(v.outcome, Outcome::Fail);
  EXPECT_EQ(v.summaryLines(), std::vector<std::string>{"  FAIL (piglit): 1% of pixels above "
                                                       "0.0117 > 0%; max error 0.0118 > 0.0117 "
                                                       "(hardfail)"});
}

TEST(Verdict, ExactFailsOnAnyDifference) {
  EXPECT_EQ(ThreeOff(0).judged(presetTolerance("exact")).outcome, Outcome::Pass);
  EXPECT_EQ(ThreeOff(1).judged(presetTolerance("exact")).outcome, Outcome::Fail);
  ThreeOff coverage(0);
  coverage.b.pixel(3, 3)[3] = 0.0f;
  EXPECT_EQ(coverage.judged(presetTolerance("exact")).outcome, Outcome::Fail);
}

TEST(Verdict, BlenderAllowsOnePercentAboveFail) {
  EXPECT_EQ(ThreeOff(1).judged(presetTolerance("blender")).outcome, Outcome::Pass);
  EXPECT_EQ(ThreeOff(2).judged(presetTolerance("blender")).outcome, Outcome::Fail);
}

TEST(Verdict, TightestGivesTheMeasuredFigures) {
  Tolerance t;
  t.fail = 0.1;
  t.failpercent = 10;
  t.hardfail = 0.9;
  t.maxBadPixels = 50;
  t.badThreshold = 0.2;
  t.minPsnrDb = 20;
  t.maxError = 1;
  t.maxCoverageMismatch = 0.5;
  const Verdict v = ThreeOff().judged(t);
  const nlohmann::json& j = v.tightest;
  EXPECT_EQ(j["fail"], 0.1);  // thresholds stay; the share above them tightens
  EXPECT_EQ(j["failpercent"], 3.0);
  EXPECT_EQ(j["hardfail"], 0.5);
  EXPECT_EQ(j["max_bad_pixels"], 3);
  EXPECT_EQ(j["bad_threshold"], 0.2);
  EXPECT_NEAR(j["min_psnr_db"].get<double>(), 10 * std::log10(400.0), 1e-9);
  EXPECT_EQ(j["max_error"], 0.5);
  EXPECT_EQ(j["max_coverage_mismatch"], 0.0);
  EXPECT_TRUE(j["preset"].is_null());
  ASSERT_EQ(v.summaryLines().size(), 2u);
  EXPECT_EQ(v.summaryLines()[1],
            "  could be tightened to: failpercent 3%, hardfail 0.5, max_bad_pixels 3, "
            "min_psnr_db 26.02, max_error 0.5, max_coverage_mismatch 0");
}

TEST(Verdict, TightestToleranceStillPasses) {
  Tolerance t = presetTolerance("blender");
  t.hardfail = 1;
  t.warn = 0.01;
  t.warnpercent = 50;
  t.positionRadius = 2;
  t.positionThreshold = 0.6;
  t.minPsnrDb = 10;
  const ThreeOff s(1);
  const Verdict loose = s.judged(t);
  ASSERT_EQ(loose.outcome, Outcome::Pass);
  const Verdict tight = s.judged(Tolerance::fromJson(loose.tightest, "tightest"));
  EXPECT_EQ(tight.outcome, Outcome::Pass);
  for (const Check& c : tight.checks) {
    if (c.name != "non_finite" && c.name != "position_deviation") {
      EXPECT_EQ(c.margin(), 0.0) << c.name;
    }
  }
}

TEST(Verdict, PassListsEveryCheckWithItsMargin) {
  const Verdict v = ThreeOff(1).judged(presetTolerance("blender"));
  EXPECT_EQ(v.summaryLines(),
            (std::vector<std::string>{"  PASS (blender): 1% of pixels above 0.016 <= 1%",
                                      "  could be tightened to: failpercent 1%"}));
}

TEST(Verdict, JsonHasEveryCheck) {
  const Verdict v = ThreeOff().judged(presetTolerance("piglit"));
  const nlohmann::json j = v.toJson();
  EXPECT_EQ(j["outcome"], "FAIL");
  EXPECT_EQ(j["preset"], "piglit");
  ASSERT_EQ(j["checks"].size(), 3u);
  EXPECT_EQ(j["checks"][1]["name"], "failpercent");
  EXPECT_EQ(j["checks"][1]["value"], 3.0);
  EXPECT_EQ(j["checks"][1]["limit"], 0.0);
  EXPECT_EQ(j["checks"][1]["margin"], -3.0);
  EXPECT_EQ(j["checks"][1]["pass"], false);
  EXPECT_EQ(j["checks"][1]["warn_only"], false);
  EXPECT_EQ(j["checks"][2]["name"], "hardfail");
}

}  // namespace
}  // namespace phongdiff::report
