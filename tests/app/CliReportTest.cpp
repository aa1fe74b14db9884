// check --out DIR writes DIR/report.html: one case, software vs GL, whose verdict is the
// one check exits with, and whose pictures are the files beside it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "CliRun.hpp"

namespace phongdiff::test {
namespace {
using ::testing::HasSubstr;

std::string q(const std::string& path) {
  return "'" + path + "'";
}

// The src values of every <img> in the page.
std::vector<std::string> imageSources(const std::string& page) {
  std::vector<std::string> sources;
  for (std::size_t p = page.find("<img src=\""); p != std::string::npos;
       p = page.find("<img src=\"", p + 1)) {
    const std::size_t start = p + 10;
    sources.push_back(page.substr(start, page.find('"', start) - start));
  }
  return sources;
}

TEST(CliReport, CheckReportShowsTheVerdictItExitsWith) {
  TempDir d;
  const std::string out = d.file("c");
  const CliResult ok = runPhongdiff("check --size 24x16 --out " + q(out));
  ASSERT_EQ(ok.exitCode, 0) << ok.err;
  const std::string page = slurp(out + "/report.html");
  ASSERT_FALSE(page.empty());
  EXPECT_THAT(page, HasSubstr("<h1>phongdiff check: default</h1>"));
  EXPECT_THAT(page, HasSubstr("<section class=\"case PASS\""));
  EXPECT_THAT(page, HasSubstr("<th>min_psnr_db</th>"));
  const auto m = nlohmann::json::parse(slurp(out + "/metrics.json"));
  if (const auto& psnr = m.at("metrics").at("psnr_db"); psnr.is_number()) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f dB", psnr.get<double>());
    EXPECT_THAT(page, HasSubstr(text)) << text;
  }
  const std::vector<std::string> sources = imageSources(page);
  EXPECT_FALSE(sources.empty());
  for (const std::string& src : sources)
    EXPECT_TRUE(std::filesystem::is_regular_file(out + "/" + src)) << src;
  EXPECT_NE(std::find(sources.begin(), sources.end(), "heatmap.png"), sources.end());

  // An impossible PSNR bound: check exits 1 and the report says FAIL, naming the check.
  const CliResult bad = runPhongdiff("check --size 24x16 --min-psnr 1000 --out " + q(out));
  const std::string failed = slurp(out + "/report.html");
  const bool identical = m.at("metrics").at("identical").get<bool>();
  EXPECT_EQ(bad.exitCode, identical ? 0 : 1) << bad.out;
  EXPECT_THAT(failed, HasSubstr(identical ? "<section class=\"case PASS\""
                                          : "<section class=\"case FAIL\""));
  if (!identical) {
    EXPECT_THAT(failed, HasSubstr("<td class=\"bad\">fail</td>"));
  }
}

}  // namespace
}  // namespace phongdiff::test
