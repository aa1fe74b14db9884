// compare --out's report.html over its picture set, and comparisonCase's judging.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "compare/TestImages.hpp"
#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/Heatmap.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/core/OutputDirectory.hpp"
#include "phongdiff/report/CompareReport.hpp"
#include "phongdiff/report/HtmlReport.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::report {
namespace {

using compare::test::grey;
using ::testing::HasSubstr;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(CompareReport, WritesTheReportOverThePictureSetBeforeCommit) {
  test::TempDir dir;
  const core::Image a = grey(6, 4, 0.2f), b = grey(6, 4, 0.6f);
  const compare::Comparison c = compare::compare(a, b);
  Tolerance t;
  t.minPsnrDb = 50.0;
  const Verdict v = judge(c, a, b, t);
  ASSERT_EQ(v.outcome, Outcome::Fail);
  {
    core::OutputDirectory out(dir.file("o"),
                              {"a.png", "b.png", "heatmap.png", "signed.png", kReportName});
    out.write("a.png", [&](const std::string& p) { compare::writeImage(p, a); });
    out.write("b.png", [&](const std::string& p) { compare::writeImage(p, b); });
    out.write("heatmap.png", [&](const std::string& p) { compare::writeHeatmap(p, c.errors); });
    writeCompareReport(out, "phongdiff compare", "x.exr vs y.exr", c, v, t, "x.exr", "y.exr");
    out.commit();
  }
  const std::string page = slurp(dir.file("o/report.html"));
  EXPECT_THAT(page, HasSubstr("<section class=\"case FAIL\""));
  EXPECT_THAT(page, HasSubstr("<span class=\"name\">x.exr vs y.exr</span>"));
  for (const char* src : {"a.png", "b.png", "heatmap.png"})
    EXPECT_THAT(page, HasSubstr(std::string("<img src=\"") + src + "\"")) << src;
  EXPECT_THAT(page, HasSubstr("missing: signed.png"));  // not written here
  EXPECT_THAT(page, HasSubstr("<figcaption>x.exr</figcaption>"));
  EXPECT_THAT(page, HasSubstr("<th>min_psnr_db</th>"));
}

TEST(CompareReport, ComparisonCaseJudgesTheComparison) {
  const core::Image a = grey(6, 4, 0.2f), b = grey(6, 4, 0.6f);
  Tolerance t;
  t.minPsnrDb = 50.0;
  const CaseResult differ = comparisonCase("d", compare::compare(a, b), a, b, t, {}, 1.5);
  EXPECT_EQ(differ.verdict.outcome, Outcome::Fail);
  EXPECT_TRUE(differ.failed());
  EXPECT_DOUBLE_EQ(differ.seconds, 1.5);
  EXPECT_NEAR(differ.metrics->all.maxAbsError, 0.4, 1e-6);
  const CaseResult same = comparisonCase("s", compare::compare(a, a), a, a, t, {});
  EXPECT_EQ(same.verdict.outcome, Outcome::Pass);
  EXPECT_EQ(same.tolerance.minPsnrDb, 50.0);
}

}  // namespace
}  // namespace phongdiff::report
