// The HTML report's text: escaping, order, images (relative or embedded), tables.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "phongdiff/report/HtmlReport.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::report {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

CaseResult named(const std::string& name, Outcome outcome) {
  CaseResult c;
  c.name = name;
  c.verdict.outcome = outcome;
  return c;
}

std::size_t position(const std::string& page, const std::string& text) {
  const std::size_t p = page.find(text);
  EXPECT_NE(p, std::string::npos) << text;
  return p;
}

TEST(HtmlReport, CaseNameWithScriptTagIsEscaped) {
  CaseResult c = named("<script>alert('x')</script>", Outcome::Fail);
  c.updateCommand = "phongdiff regress --update \"a&b\" <in>";
  c.error = "cannot read <file>";
  const std::string page = htmlReport("suite <b>", {c});
  EXPECT_THAT(page, Not(HasSubstr("<script>alert")));
  EXPECT_THAT(page, HasSubstr("&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt;"));
  EXPECT_THAT(page, HasSubstr("phongdiff regress --update &quot;a&amp;b&quot; &lt;in&gt;"));
  EXPECT_THAT(page, HasSubstr("cannot read &lt;file&gt;"));
  EXPECT_THAT(page, HasSubstr("<h1>suite &lt;b&gt;</h1>"));
  EXPECT_THAT(page, Not(HasSubstr("<b>")));
}

TEST(HtmlReport, FailuresComeFirstThenWarningsThenPasses) {
  CaseResult crashed = named("case-crashed", Outcome::Pass);
  crashed.error = "renderer could not run";
  const std::string page = htmlReport(
      "suite", {named("case-pass-1", Outcome::Pass), named("case-warn", Outcome::Warn),
                named("case-fail", Outcome::Fail), named("case-pass-2", Outcome::Pass), crashed});
  const std::size_t main = position(page, "<main>");
  const auto at = [&](const std::string& name) {
    return page.find("<span class=\"name\">" + name + "</span>", main);
  };
  // A case that could not run counts as a failure even though its verdict is empty.
  EXPECT_LT(at("case-fail"), at("case-crashed"));
  EXPECT_LT(at("case-crashed"), at("case-warn"));
  EXPECT_LT(at("case-warn"), at("case-pass-1"));
  EXPECT_LT(at("case-pass-1"), at("case-pass-2"));  // stable within a group
  EXPECT_NE(at("case-pass-2"), std::string::npos);
  EXPECT_THAT(page, HasSubstr("5 cases"));
  EXPECT_NE(htmlReport("one", {crashed}).find("1 case<"), std::string::npos);
  EXPECT_THAT(page, HasSubstr("2 FAIL"));
  EXPECT_THAT(page, HasSubstr("1 WARN"));
  EXPECT_THAT(page, HasSubstr("2 PASS"));
  EXPECT_THAT(page, HasSubstr("could not run: renderer could not run"));
}

TEST(HtmlReport, HasNoNetworkReference) {
  CaseResult c = named("x", Outcome::Pass);
  c.metrics = compare::Metrics{};
  c.metrics->all.psnrDb = 40.0;
  const std::string page = htmlReport("suite", {c});
  EXPECT_THAT(page, Not(HasSubstr("http:")));
  EXPECT_THAT(page, Not(HasSubstr("https:")));
  EXPECT_THAT(page, Not(HasSubstr("src=\"//")));
  EXPECT_THAT(page, Not(HasSubstr("@import")));
  EXPECT_THAT(page, Not(HasSubstr("<link")));
}

TEST(HtmlReport, MetricsTableShowsTheFigures) {
  CaseResult full = named("full", Outcome::Fail);
  compare::Metrics& m = full.metrics.emplace();
  m.all.psnrDb = 37.254;
  m.all.maxAbsError = 0.25;
  m.all.maxAbsErrorX = 3;
  m.all.maxAbsErrorY = 4;
  m.all.maxAbsErrorChannel = 1;
  m.all.coverageMismatch = 12;
  m.coveredA = 100;
  m.coveredB = 90;
  m.classes.coverage.pixels = 12;
  m.classes.coverage.psnrDb = 10.0;
  m.classes.coverage.maxAbsError = 1.0;
  m.classes.ids = false;  // visibility and same_triangle unknown
  CaseResult identical = named("identical", Outcome::Pass);
  identical.metrics.emplace().identical = true;  // no PSNR: mse 0
  CaseResult notRun = named("not-run", Outcome::Fail);
  notRun.error = "the golden is unreadable";
  const std::string page = htmlReport("suite", {full, identical, notRun});
  EXPECT_THAT(page, HasSubstr("37.25 dB"));
  EXPECT_THAT(page, HasSubstr("0.25 at (3, 4, G)"));
  EXPECT_THAT(page, HasSubstr("12 (covered 100 / 90)"));
  EXPECT_THAT(page, HasSubstr("<th>visibility</th><td colspan=\"3\">n/a (no ids)</td>"));
  EXPECT_THAT(page, HasSubstr(compare::DifferenceClasses::kNoIdsNote));
  EXPECT_THAT(page, HasSubstr("&infin; (mse 0)"));
  // A class without pixels has no figures (not an infinite PSNR).
  EXPECT_THAT(
      page, HasSubstr("<th>background</th><td class=\"num\">0</td><td class=\"num\">&mdash;</td>"));
  EXPECT_THAT(page, HasSubstr("<th>SSIM</th><td class=\"num\">&mdash;</td>"));
  // A case that did not run has no figures at all.
  const std::size_t notRunAt = position(page, "<span class=\"name\">not-run</span>");
  EXPECT_GT(page.find("<caption>Metrics</caption>", notRunAt), page.find("</section>", notRunAt));
  EXPECT_THAT(page, Not(HasSubstr("<caption>&#xA7FB;LIP</caption>")));  // no FLIP here
}

// With ꟻLIP, its figures get a table and its map a place beside the heatmap.
TEST(HtmlReport, FlipFiguresAndMapAreShownWhenComputed) {
  test::TempDir dir;
  dir.write("flip.png", "png");
  CaseResult c = named("c", Outcome::Pass);
  compare::FlipFigures& f = c.metrics.emplace().flip.emplace();
  f.mode = compare::FlipMode::Hdr;
  f.ppd = 67.02f;
  f.mean = 0.1234567;
  f.weightedMedian = 0.25;
  f.max = 0.75;
  f.exposures = compare::FlipExposures{-2.5f, 1.25f, 4};
  c.flip = "flip.png";
  const std::string page = htmlReport("suite", {c}, {false, dir.path().string()});
  EXPECT_THAT(page, HasSubstr("<caption>&#xA7FB;LIP</caption>"));
  EXPECT_THAT(
      page,
      HasSubstr("<th>mode</th><td class=\"num\">HDR-FLIP, aces, 4 exposures -2.5 to 1.25</td>"));
  EXPECT_THAT(page, HasSubstr("<th>mean</th><td class=\"num\">0.123457</td>"));
  EXPECT_THAT(page, HasSubstr("<figure class=\"flip-map\"><img src=\"flip.png\""));
}

TEST(HtmlReport, ChecksShowValueLimitAndResult) {
  CaseResult c = named("c", Outcome::Warn);
  c.verdict.checks = {{"min_psnr_db", 41.5, 50.0, false, false, "PSNR 41.5 dB < 50 dB", true},
                      {"warn", 0.01, 0.004, false, true, "warn text"},
                      {"max_error", 0.001, 0.01, true, false, ""},
                      {"min_psnr_db", HUGE_VAL, 60.0, true, false, "equal colours", true}};
  const std::string page = htmlReport("suite", {c});
  EXPECT_THAT(
      page,
      HasSubstr("<th>min_psnr_db</th><td class=\"num\">41.5</td><td class=\"num\">&ge; 50</td>"
                "<td class=\"bad\">fail</td><td>PSNR 41.5 dB &lt; 50 dB</td>"));
  EXPECT_THAT(page, HasSubstr("<td class=\"warnonly\">warn</td>"));
  EXPECT_THAT(page, HasSubstr("<td class=\"num\">0.001</td><td class=\"num\">&le; 0.01</td>"
                              "<td class=\"ok\">pass</td>"));
  EXPECT_THAT(page, HasSubstr("<td class=\"num\">&infin;</td><td class=\"num\">&ge; 60</td>"));
}

TEST(HtmlReport, ToleranceShowsTheLimitsInUseAndTheTightestPassing) {
  CaseResult c = named("c", Outcome::Pass);
  c.tolerance = presetTolerance("piglit");
  c.tolerance.minPsnrDb = 45.0;
  c.verdict.tightest = {{"min_psnr_db", 51.25}};
  const std::string page = htmlReport("suite", {c});
  const std::size_t table =
      position(page, "<table class=\"tolerance\"><caption>Tolerance (piglit)");
  const std::size_t end = page.find("</table>", table);
  EXPECT_LT(
      page.find("<th>min_psnr_db</th><td class=\"num\">45</td><td class=\"num\">51.25</td>", table),
      end);
  EXPECT_LT(page.find("<th>fail</th>", table), end);
  EXPECT_LT(page.find("<th>failpercent</th><td class=\"num\">0</td>", table), end);
  // Limits piglit leaves unset, and their companions, are not rows.
  EXPECT_GT(page.find("position_threshold", table), end);
  EXPECT_GT(page.find("bad_threshold", table), end);
  EXPECT_GT(page.find("warnpercent", table), end);
  EXPECT_GT(page.find("edge_tolerance_px", table), end);
}

TEST(HtmlReport, MissingImageIsShownAsMissingNotAsABrokenLink) {
  test::TempDir dir;
  CaseResult c = named("c", Outcome::Fail);
  c.imageA = "nowhere.png";
  const std::string page = htmlReport("suite", {c}, {false, dir.path().string()});
  EXPECT_THAT(page, Not(HasSubstr("<img")));
  EXPECT_THAT(page, HasSubstr("missing: nowhere.png"));
}

TEST(HtmlReport, RelativeImagesArePercentEncodedAndGetSliderAndFlip) {
  test::TempDir dir;
  dir.write("my pic#1.png", "not decoded here");
  dir.write("b.png", "b");
  CaseResult c = named("c", Outcome::Pass);
  c.imageA = "my pic#1.png";
  c.imageB = "b.png";
  c.metrics = compare::Metrics{};
  c.metrics->width = 8;
  c.metrics->height = 4;
  const std::string page = htmlReport("suite", {c}, {false, dir.path().string()});
  EXPECT_THAT(page, HasSubstr("src=\"my%20pic%231.png\""));
  EXPECT_THAT(page, HasSubstr("<figure class=\"slider\">"));
  EXPECT_THAT(page, HasSubstr("<figure class=\"flip\" data-showing=\"a\""));
  EXPECT_THAT(page, HasSubstr("type=\"range\""));
  // An 8x4 render is shown at zoom 32 (pixelated), like the heatmap's enlargement.
  EXPECT_THAT(page, HasSubstr("width=\"256\" height=\"128\""));
  EXPECT_THAT(page, HasSubstr("image-rendering: pixelated"));
}

TEST(HtmlReport, EmbeddedImagesAreBase64DataUrisOfTheFiles) {
  test::TempDir dir;
  dir.write("a.png", "Man");
  dir.write("b.png", "Ma");
  dir.write("h.png", std::string("\xff\xfe\x00", 3));
  CaseResult c = named("c", Outcome::Pass);
  c.imageA = "a.png";
  c.imageB = "b.png";
  c.heatmap = "h.png";
  const std::string page = htmlReport("suite", {c}, {true, dir.path().string()});
  EXPECT_THAT(page, HasSubstr("src=\"data:image/png;base64,TWFu\""));
  EXPECT_THAT(page, HasSubstr("src=\"data:image/png;base64,TWE=\""));
  EXPECT_THAT(page, HasSubstr("src=\"data:image/png;base64,//4A\""));
  EXPECT_THAT(page, Not(HasSubstr("a.png\"")));
}

TEST(HtmlReport, WriterLooksImagesUpBesideTheReportAndReplacesItWhole) {
  test::TempDir dir;
  dir.write("a.png", "a");
  dir.write("report.html", "old");
  CaseResult c = named("c", Outcome::Pass);
  c.imageA = "a.png";
  writeHtmlReport(dir.file("report.html"), "suite", {c});
  std::ifstream in(dir.file("report.html"));
  const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(page, HasSubstr("<img src=\"a.png\""));
  EXPECT_THAT(page, Not(HasSubstr("missing:")));
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"a.png", "report.html"}));
}

TEST(HtmlReport, UpdateCommandIsShownOnlyWhenSet) {
  CaseResult with = named("with", Outcome::Fail);
  with.updateCommand = "phongdiff regress suite.json --update with";
  const std::string page = htmlReport("suite", {with, named("without", Outcome::Pass)});
  EXPECT_THAT(page,
              HasSubstr("<pre><code>phongdiff regress suite.json --update with</code></pre>"));
  EXPECT_THAT(page.substr(page.find("<span class=\"name\">without</span>")),
              Not(HasSubstr("<pre>")));
}

TEST(HtmlReport, CaseResultFromCarriesEveryPart) {
  Verdict v;
  v.outcome = Outcome::Warn;
  Tolerance t;
  t.minPsnrDb = 45.0;
  compare::Metrics m;
  m.all.psnrDb = 1.0;
  const CaseResult c =
      caseResultFrom("n", m, v, t, {"a.png", "b.png", "h.png", "s.png", "software", "GL", "f.png"});
  EXPECT_EQ(c.name, "n");
  EXPECT_EQ(c.verdict.outcome, Outcome::Warn);
  EXPECT_EQ(c.tolerance.minPsnrDb, 45.0);
  EXPECT_EQ(c.metrics->all.psnrDb, 1.0);
  EXPECT_EQ(c.imageA, "a.png");
  EXPECT_EQ(c.imageB, "b.png");
  EXPECT_EQ(c.heatmap, "h.png");
  EXPECT_EQ(c.signedHeatmap, "s.png");
  EXPECT_EQ(c.flip, "f.png");
  EXPECT_EQ(c.labelA, "software");
  EXPECT_EQ(c.labelB, "GL");
  EXPECT_FALSE(c.failed());
}

}  // namespace
}  // namespace phongdiff::report
