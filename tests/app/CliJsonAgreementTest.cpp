// compare's JSON is the library's (report::comparisonJson over compare::compare and
// report::judge), so that another front end (the Python module) gives the same figures.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "CliRun.hpp"
#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/report/ComparisonJson.hpp"
#include "phongdiff/report/Verdict.hpp"

namespace phongdiff::test {
namespace {

TEST(CliJsonAgreement, CompareJsonEqualsTheLibrarysComparisonJson) {
  TempDir dir;
  const std::string a = dir.file("a.exr"), b = dir.file("b.exr"), json = dir.file("m.json");
  ASSERT_EQ(runPhongdiff("render --size 40x30 --shader gouraud -o '" + a + "'").exitCode, 0);
  ASSERT_EQ(runPhongdiff("render --size 40x30 --renderer gl -o '" + b + "'").exitCode, 0);
  const CliResult r =
      runPhongdiff("compare '" + a + "' '" + b + "' --tolerance piglit --json '" + json + "'");
  ASSERT_TRUE(r.exitCode == 0 || r.exitCode == 1) << r.err;
  const core::Image ia = compare::readImage(a), ib = compare::readImage(b);
  const compare::Comparison c = compare::compare(ia, ib);
  const report::Tolerance t = report::presetTolerance("piglit");
  const report::Verdict v = report::judge(c, ia, ib, t);
  const nlohmann::json expected = report::comparisonJson(c, t, v);
  const nlohmann::json got = nlohmann::json::parse(slurp(json));
  EXPECT_EQ(got, nlohmann::json::parse(expected.dump()));  // NaN as the file holds it: null
  EXPECT_EQ(got.at("pass").get<bool>(), r.exitCode == 0);
  EXPECT_FALSE(got.at("identical").get<bool>());  // gouraud against phong: a real difference
}

}  // namespace
}  // namespace phongdiff::test
