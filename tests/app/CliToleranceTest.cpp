// The tolerance options accept exactly what the same fields of a suite file accept
// (report::toleranceValueProblem is the one rule), and check's default tolerance is
// report::Tolerance::checkDefault().
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "CliRun.hpp"
#include "compare/TestImages.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/report/Tolerance.hpp"

namespace phongdiff::test {
namespace {

using compare::test::grey;

using ::testing::HasSubstr;
using ::testing::StartsWith;

bool suiteAccepts(const std::string& key, const std::string& value) {
  try {
    (void)report::Tolerance::fromJson(nlohmann::json{{key, nlohmann::json::parse(value)}}, "s");
    return true;
  } catch (const core::InputError&) {
    return false;
  }
}

TEST(CliTolerance, EveryOptionAcceptsWhatItsSuiteFieldAccepts) {
  TempDir dir;
  const std::string a = dir.file("a.png");
  compare::writeImage(a, grey(4, 4, 0.5f));
  const std::vector<std::pair<std::string, std::string>> fields = {
      {"--fail", "fail"},
      {"--failpercent", "failpercent"},
      {"--hardfail", "hardfail"},
      {"--warn", "warn"},
      {"--warnpercent", "warnpercent"},
      {"--max-bad-pixels", "max_bad_pixels"},
      {"--bad-threshold", "bad_threshold"},
      {"--position-radius", "position_radius"},
      {"--position-threshold", "position_threshold"},
      {"--min-psnr", "min_psnr_db"},
      {"--max-error", "max_error"},
      {"--max-coverage-mismatch", "max_coverage_mismatch"},
      {"--edge-tolerance", "edge_tolerance_px"}};
  // Each field's edges: negative, zero, fractions, the integer ranges' ends and beyond.
  const std::vector<std::string> values = {
      "-1", "0",   "0.5",   "1",     "1.5",           "16",           "17", "64",
      "65", "100", "100.5", "1e300", "1099511627776", "1099511627777"};
  int refused = 0;
  for (const auto& [option, key] : fields)
    for (const std::string& value : values) {
      const bool accepted = suiteAccepts(key, value);
      const CliResult r = runPhongdiff("compare '" + a + "' '" + a + "' " + option + " " + value);
      EXPECT_EQ(r.exitCode, accepted ? 0 : 2) << option << " " << value << ": " << r.err;
      if (accepted) continue;
      ++refused;
      // The library's words, after the option's name; the flag is the CLI's to name.
      EXPECT_THAT(r.err, StartsWith("phongdiff: " + option + ": expected ")) << r.err;
      EXPECT_THAT(r.err, HasSubstr("got '" + value + "'")) << r.err;
      EXPECT_EQ(r.errLines(), 1) << r.err;
    }
  EXPECT_GT(refused, 30);  // the table exercises both sides
  // Not numbers at all: refused by both readers.
  for (const auto& [option, key] : fields) {
    const CliResult r = runPhongdiff("compare '" + a + "' '" + a + "' " + option + " nan");
    EXPECT_EQ(r.exitCode, 2) << option << ": " << r.err;
  }
}

TEST(CliTolerance, CheckWithoutAPresetJudgesByTheLibrarysCheckDefault) {
  TempDir dir;
  const std::string out = dir.file("check");
  const CliResult r = runPhongdiff("check --size 48x36 --out '" + out + "'");
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  const nlohmann::json metrics = nlohmann::json::parse(slurp(dir / "check" / "metrics.json"));
  const report::Tolerance expected = report::Tolerance::checkDefault();
  EXPECT_EQ(metrics.at("tolerance"), expected.toJson());
  // The documented limits (docs/verdicts.md).
  EXPECT_EQ(metrics.at("tolerance").at("min_psnr_db"), 50.0);
  EXPECT_EQ(metrics.at("tolerance").at("max_coverage_mismatch"), 0.001);
  // A preset replaces the default as a whole.
  const CliResult p = runPhongdiff("check --size 48x36 --tolerance deqp --out '" + out + "'");
  ASSERT_EQ(p.exitCode, 0) << p.out << p.err;
  const nlohmann::json withPreset = nlohmann::json::parse(slurp(dir / "check" / "metrics.json"));
  EXPECT_EQ(withPreset.at("tolerance"), report::presetTolerance("deqp").toJson());
}

}  // namespace
}  // namespace phongdiff::test
