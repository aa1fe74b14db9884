// The HTML report as a browser sees it: headless Chromium loads a report of real
// comparisons (small PNGs beside it, or embedded), runs its scripts, and the test reads
// the resulting DOM (--dump-dom). Skipped when no Chromium is installed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/Heatmap.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/report/HtmlReport.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::report {
namespace {
using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;

// PHONGDIFF_CHROMIUM names the browser; otherwise the usual Debian names on PATH.
std::string findChromium() {
  if (const char* env = std::getenv("PHONGDIFF_CHROMIUM"); env != nullptr && *env != '\0')
    return fs::exists(env) ? env : "";
  const char* path = std::getenv("PATH");
  if (path == nullptr) return "";
  const std::string dirs = path;
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    std::size_t start = 0;
    while (start <= dirs.size()) {
      const std::size_t colon = std::min(dirs.find(':', start), dirs.size());
      const fs::path candidate = fs::path(dirs.substr(start, colon - start)) / name;
      if (!candidate.parent_path().empty() && fs::exists(candidate)) return candidate.string();
      start = colon + 1;
    }
  }
  return "";
}

// The DOM after the page's scripts ran. The profile lives in `dir` so that parallel
// runs do not share one.
std::string dumpDom(const std::string& chromium, const test::TempDir& dir, const std::string& url) {
  const std::string command = "timeout 120 '" + chromium +
                              "' --headless --no-sandbox --disable-gpu --no-first-run "
                              "--user-data-dir='" +
                              dir.file("profile") + "' --dump-dom '" + url + "' 2>/dev/null";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return "";
  std::string out;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  ::pclose(pipe);
  return out;
}

core::Image filled(int w, int h, float v) {
  core::Image image(w, h);
  for (int i = 0; i < w * h; ++i) {
    image.rgba[i * 4 + 0] = image.rgba[i * 4 + 1] = image.rgba[i * 4 + 2] = v;
    image.rgba[i * 4 + 3] = 1.0f;
  }
  return image;
}

struct Report {
  std::string path;
  std::string failingPsnr;  // as the page prints it
};

// Two cases of 8x6 renders: "bright square" differs (FAIL), "same grey" is identical
// (PASS); the passing one is listed first, so the report must reorder them.
Report writeReport(const test::TempDir& dir, bool embed) {
  const core::Image grey = filled(8, 6, 0.5f);
  core::Image square = grey;
  for (int y = 1; y < 4; ++y)
    for (int x = 2; x < 6; ++x) square.pixel(x, y)[0] = 1.0f;
  compare::writeImage(dir.file("grey.png"), grey);
  compare::writeImage(dir.file("square.png"), square);

  const compare::Comparison differ = compare::compare(square, grey);
  const compare::Comparison same = compare::compare(grey, grey);
  compare::writeHeatmap(dir.file("square_heatmap.png"), differ.errors);
  compare::writeHeatmap(dir.file("grey_heatmap.png"), same.errors);

  Verdict fail;
  fail.outcome = Outcome::Fail;
  fail.checks = {{"min_psnr_db", *differ.metrics.all.psnrDb, 50.0, false, false, "PSNR low"}};
  Verdict pass;
  pass.checks = {{"min_psnr_db", 200.0, 50.0, true, false, ""}};
  Tolerance t;
  t.minPsnrDb = 50.0;
  CaseResult passing = caseResultFrom("same grey", same.metrics, pass, t,
                                      {"grey.png", "grey.png", "grey_heatmap.png", "", "A", "B"});
  CaseResult failing =
      caseResultFrom("bright square", differ.metrics, fail, t,
                     {"square.png", "grey.png", "square_heatmap.png", "", "software", "GL"});
  failing.updateCommand = "phongdiff regress suite.json --update 'bright square'";
  const std::string path = dir.file(embed ? "embedded.html" : "report.html");
  writeHtmlReport(path, "browser test suite", {passing, failing}, {embed, ""});
  char psnr[32];
  std::snprintf(psnr, sizeof psnr, "%.2f dB", *differ.metrics.all.psnrDb);
  return {path, psnr};
}

// The src of every <img>, read by hand (as every tag here): std::regex recurses per
// character, a data URI is long, and GCC's sanitizer build warns inside <regex>.
std::vector<std::string> imageSources(const std::string& dom) {
  std::vector<std::string> sources;
  for (std::size_t p = dom.find("<img"); p != std::string::npos; p = dom.find("<img", p + 1)) {
    const std::size_t end = dom.find('>', p);
    const std::size_t src = dom.find(" src=\"", p);
    if (src == std::string::npos || src > end) {
      sources.push_back("(no src)");
      continue;
    }
    const std::size_t start = src + 6;
    sources.push_back(dom.substr(start, dom.find('"', start) - start));
  }
  return sources;
}

class HtmlReportBrowser : public ::testing::Test {
 protected:
  void SetUp() override {
    chromium_ = findChromium();
    if (chromium_.empty())
      GTEST_SKIP() << "no Chromium (chromium on PATH or PHONGDIFF_CHROMIUM): "
                      "scripts/install-deps.sh installs it";
  }
  std::string chromium_;
};

TEST_F(HtmlReportBrowser, FailingCaseFirstFiguresShownImagesResolve) {
  test::TempDir dir;
  const Report r = writeReport(dir, false);
  const std::string dom = dumpDom(chromium_, dir, "file://" + r.path);
  ASSERT_THAT(dom, HasSubstr("data-scripts=\"ran\"")) << dom.substr(0, 2000);

  // Failing case first, in the list of cases and in the page body.
  std::vector<std::pair<std::string, std::string>> cases;  // (verdict, name) in page order
  const std::string sectionTag = "<section class=\"case ", nameTag = "<span class=\"name\">";
  for (std::size_t p = dom.find(sectionTag); p != std::string::npos;
       p = dom.find(sectionTag, p + 1)) {
    const std::size_t word = p + sectionTag.size();
    const std::size_t name = dom.find(nameTag, word) + nameTag.size();
    cases.emplace_back(dom.substr(word, dom.find('"', word) - word),
                       dom.substr(name, dom.find('<', name) - name));
  }
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(cases[0], (std::pair<std::string, std::string>{"FAIL", "bright square"}));
  EXPECT_EQ(cases[1], (std::pair<std::string, std::string>{"PASS", "same grey"}));

  EXPECT_THAT(dom, HasSubstr(r.failingPsnr)) << r.failingPsnr;
  EXPECT_THAT(dom, HasSubstr("<span class=\"verdict FAIL\">FAIL</span>"));
  EXPECT_THAT(dom, HasSubstr("1 FAIL"));
  EXPECT_THAT(dom, HasSubstr("1 PASS"));
  EXPECT_THAT(dom, HasSubstr("phongdiff regress suite.json --update 'bright square'"));

  // Every picture names a file beside the report, and the browser decoded all of them.
  const std::vector<std::string> sources = imageSources(dom);
  EXPECT_EQ(sources.size(), 2u * (3 + 2 + 2));  // A, B, heatmap; slider 2; flip 2
  for (const std::string& src : sources) {
    EXPECT_THAT(src, Not(HasSubstr(":"))) << src;
    EXPECT_TRUE(fs::is_regular_file(fs::path(r.path).parent_path() / src)) << src;
  }
  EXPECT_THAT(dom, HasSubstr("data-broken-images=\"0\""));

  // The slider and the flip exist, with the script's initial state.
  EXPECT_THAT(dom, HasSubstr("<figure class=\"slider\" data-split=\"50\">"));
  EXPECT_THAT(dom, HasSubstr("clip-path: inset(0px 50% 0px 0px)"));
  EXPECT_THAT(dom, HasSubstr("<figure class=\"flip\" data-showing=\"a\""));
}

TEST_F(HtmlReportBrowser, FlipAndSliderScriptsAct) {
  test::TempDir dir;
  const Report r = writeReport(dir, false);
  // ?flip clicks every flip once as the page loads; ?split=30 moves every slider.
  const std::string dom = dumpDom(chromium_, dir, "file://" + r.path + "?flip&split=30");
  ASSERT_THAT(dom, HasSubstr("data-scripts=\"ran\"")) << dom.substr(0, 2000);
  EXPECT_THAT(dom, Not(HasSubstr("data-showing=\"a\"")));
  EXPECT_THAT(dom, HasSubstr("<figure class=\"flip\" data-showing=\"b\""));
  EXPECT_THAT(dom, HasSubstr("showing <span class=\"showing\">GL</span>"));
  // Every A picture of a flip is hidden (the attribute inside its tag).
  const std::size_t flippedA = dom.find("<img class=\"a\"");
  ASSERT_NE(flippedA, std::string::npos);
  EXPECT_LT(dom.find("hidden", flippedA), dom.find('>', flippedA));
  EXPECT_THAT(dom, HasSubstr("<figure class=\"slider\" data-split=\"30\">"));
  EXPECT_THAT(dom, HasSubstr("clip-path: inset(0px 70% 0px 0px)"));
}

TEST_F(HtmlReportBrowser, EmbeddedReportNeedsNoOtherFile) {
  test::TempDir dir;
  const Report r = writeReport(dir, true);
  // Alone in another directory, the page still shows every picture.
  test::TempDir elsewhere;
  const std::string moved = elsewhere.file("alone.html");
  fs::copy_file(r.path, moved);
  const std::string dom = dumpDom(chromium_, elsewhere, "file://" + moved);
  ASSERT_THAT(dom, HasSubstr("data-scripts=\"ran\"")) << dom.substr(0, 2000);
  const std::vector<std::string> sources = imageSources(dom);
  EXPECT_EQ(sources.size(), 14u);
  for (const std::string& src : sources)
    EXPECT_EQ(src.rfind("data:image/png;base64,", 0), 0u) << src.substr(0, 80);
  EXPECT_THAT(dom, HasSubstr("data-broken-images=\"0\""));
  EXPECT_THAT(dom, HasSubstr(r.failingPsnr));
}

}  // namespace
}  // namespace phongdiff::report
