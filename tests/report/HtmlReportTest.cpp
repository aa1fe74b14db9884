// The HTML report's text: escaping, order, images (relative or embedded), tables.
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
  EXPECT_EQ(page.find("<script>alert"), std::string::npos);
  EXPECT_NE(page.find("&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(page.find("phongdiff regress --update &quot;a&amp;b&quot; &lt;in&gt;"),
            std::string::npos);
  EXPECT_NE(page.find("cannot read &lt;file&gt;"), std::string::npos);
  EXPECT_NE(page.find("<h1>suite &lt;b&gt;</h1>"), std::string::npos);
  EXPECT_EQ(page.find("<b>"), std::string::npos);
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
  EXPECT_NE(page.find("5 cases"), std::string::npos);
  EXPECT_NE(htmlReport("one", {crashed}).find("1 case<"), std::string::npos);
  EXPECT_NE(page.find("2 FAIL"), std::string::npos);
  EXPECT_NE(page.find("1 WARN"), std::string::npos);
  EXPECT_NE(page.find("2 PASS"), std::string::npos);
  EXPECT_NE(page.find("could not run: renderer could not run"), std::string::npos);
}

TEST(HtmlReport, HasNoNetworkReference) {
  CaseResult c = named("x", Outcome::Pass);
  c.metrics = compare::Metrics{};
  c.metrics->all.psnrDb = 40.0;
  const std::string page = htmlReport("suite", {c});
  EXPECT_EQ(page.find("http:"), std::string::npos);
  EXPECT_EQ(page.find("https:"), std::string::npos);
  EXPECT_EQ(page.find("src=\"//"), std::string::npos);
  EXPECT_EQ(page.find("@import"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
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
  EXPECT_NE(page.find("37.25 dB"), std::string::npos);
  EXPECT_NE(page.find("0.25 at (3, 4, G)"), std::string::npos);
  EXPECT_NE(page.find("12 (covered 100 / 90)"), std::string::npos);
  EXPECT_NE(page.find("<th>visibility</th><td colspan=\"3\">n/a (no ids)</td>"), std::string::npos);
  EXPECT_NE(page.find(compare::DifferenceClasses::kNoIdsNote), std::string::npos);
  EXPECT_NE(page.find("&infin; (mse 0)"), std::string::npos);
  // A class without pixels has no figures (not an infinite PSNR).
  EXPECT_NE(page.find("<th>background</th><td class=\"num\">0</td><td class=\"num\">&mdash;</td>"),
            std::string::npos);
  EXPECT_NE(page.find("<th>SSIM</th><td class=\"num\">&mdash;</td>"), std::string::npos);
  // A case that did not run has no figures at all.
  const std::size_t notRunAt = position(page, "<span class=\"name\">not-run</span>");
  EXPECT_GT(page.find("<caption>Metrics</caption>", notRunAt), page.find("</section>", notRunAt));
  EXPECT_EQ(page.find("<caption>&#xA7FB;LIP</caption>"), std::string::npos);  // no FLIP here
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
  EXPECT_NE(page.find("<caption>&#xA7FB;LIP</caption>"), std::string::npos);
  EXPECT_NE(
      page.find("<th>mode</th><td class=\"num\">HDR-FLIP, aces, 4 exposures -2.5 to 1.25</td>"),
      std::string::npos);
  EXPECT_NE(page.find("<th>mean</th><td class=\"num\">0.123457</td>"), std::string::npos);
  EXPECT_NE(page.find("<figure class=\"flip-map\"><img src=\"flip.png\""), std::string::npos);
}

TEST(HtmlReport, ChecksShowValueLimitAndResult) {
  CaseResult c = named("c", Outcome::Warn);
  c.verdict.checks = {{"min_psnr_db", 41.5, 50.0, false, false, "PSNR 41.5 dB < 50 dB", true},
                      {"warn", 0.01, 0.004, false, true, "warn text"},
                      {"max_error", 0.001, 0.01, true, false, ""},
                      {"min_psnr_db", HUGE_VAL, 60.0, true, false, "equal colours", true}};
  const std::string page = htmlReport("suite", {c});
  EXPECT_NE(
      page.find("<th>min_psnr_db</th><td class=\"num\">41.5</td><td class=\"num\">&ge; 50</td>"
                "<td class=\"bad\">fail</td><td>PSNR 41.5 dB &lt; 50 dB</td>"),
      std::string::npos);
  EXPECT_NE(page.find("<td class=\"warnonly\">warn</td>"), std::string::npos);
  EXPECT_NE(page.find("<td class=\"num\">0.001</td><td class=\"num\">&le; 0.01</td>"
                      "<td class=\"ok\">pass</td>"),
            std::string::npos);
  EXPECT_NE(page.find("<td class=\"num\">&infin;</td><td class=\"num\">&ge; 60</td>"),
            std::string::npos);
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
  EXPECT_EQ(page.find("<img"), std::string::npos);
  EXPECT_NE(page.find("missing: nowhere.png"), std::string::npos);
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
  EXPECT_NE(page.find("src=\"my%20pic%231.png\""), std::string::npos);
  EXPECT_NE(page.find("<figure class=\"slider\">"), std::string::npos);
  EXPECT_NE(page.find("<figure class=\"flip\" data-showing=\"a\""), std::string::npos);
  EXPECT_NE(page.find("type=\"range\""), std::string::npos);
  // An 8x4 render is shown at zoom 32 (pixelated), like the heatmap's enlargement.
  EXPECT_NE(page.find("width=\"256\" height=\"128\""), std::string::npos);
  EXPECT_NE(page.find("image-rendering: pixelated"), std::string::npos);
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
  EXPECT_NE(page.find("src=\"data:image/png;base64,TWFu\""), std::string::npos);
  EXPECT_NE(page.find("src=\"data:image/png;base64,TWE=\""), std::string::npos);
  EXPECT_NE(page.find("src=\"data:image/png;base64,//4A\""), std::string::npos);
  EXPECT_EQ(page.find("a.png\""), std::string::npos);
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
  EXPECT_NE(page.find("<img src=\"a.png\""), std::string::npos);
  EXPECT_EQ(page.find("missing:"), std::string::npos);
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"a.png", "report.html"}));
}

TEST(HtmlReport, UpdateCommandIsShownOnlyWhenSet) {
  CaseResult with = named("with", Outcome::Fail);
  with.updateCommand = "phongdiff regress suite.json --update with";
  const std::string page = htmlReport("suite", {with, named("without", Outcome::Pass)});
  EXPECT_NE(page.find("<pre><code>phongdiff regress suite.json --update with</code></pre>"),
            std::string::npos);
  EXPECT_EQ(page.find("<pre>", page.find("<span class=\"name\">without</span>")),
            std::string::npos);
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
