#include "phongdiff/report/HtmlReport.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>

#include "HtmlTables.hpp"
#include "HtmlText.hpp"
#include "ReportAssets.hpp"
#include "phongdiff/core/AtomicFile.hpp"
#include "phongdiff/core/TextFormat.hpp"

namespace phongdiff::report {

namespace {

Outcome outcomeOf(const CaseResult& c) {
  return c.failed() ? Outcome::Fail : c.verdict.outcome;
}

int rank(const CaseResult& c) {
  switch (outcomeOf(c)) {
    case Outcome::Fail:
      return 0;
    case Outcome::Warn:
      return 1;
    case Outcome::Pass:
      return 2;
  }
  return 2;
}

// The src of a case's image, or nullopt when it is not there.
std::optional<std::string> imageSrc(const std::string& rel, const HtmlOptions& options) {
  if (rel.empty()) return std::nullopt;
  const std::filesystem::path file = std::filesystem::path(options.imageDir) / rel;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return std::nullopt;
  if (!options.embedImages) return htmlEscape(urlPath(rel));
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return std::nullopt;
  return "data:image/png;base64," + base64(bytes);
}

// A/B pictures are shown enlarged by an integer zoom so that single pixels of a small
// render stay visible (as the heatmap does: docs/metrics.md).
std::string sizeAttributes(const std::optional<compare::Metrics>& m) {
  if (!m || m->width <= 0 || m->height <= 0) return "";
  const double w = m->width, h = m->height;
  const int zoom = std::max(1, static_cast<int>(256 / std::max(w, h)));
  return " width=\"" + core::formatText("%.0f", w * zoom) + "\" height=\"" +
         core::formatText("%.0f", h * zoom) + "\"";
}

std::string figure(const std::optional<std::string>& src, const std::string& rel,
                   const std::string& caption, const std::string& cls, const std::string& size) {
  std::string s = "<figure class=\"" + cls + "\">";
  if (src) {
    s += "<img src=\"" + *src + "\" alt=\"" + htmlEscape(caption) + "\"" + size + ">";
  } else {
    s += "<div class=\"missing\">missing: " + htmlEscape(rel) + "</div>";
  }
  return s + "<figcaption>" + htmlEscape(caption) + "</figcaption></figure>\n";
}

std::string caseSection(const CaseResult& c, int index, const HtmlOptions& options) {
  const Outcome outcome = outcomeOf(c);
  const std::string word = outcomeName(outcome);
  std::string s = "<section class=\"case " + word + "\" id=\"case-" + std::to_string(index) +
                  "\" data-outcome=\"" + word + "\">\n<h2><span class=\"verdict " + word + "\">" +
                  word + "</span><span class=\"name\">" + htmlEscape(c.name) + "</span>";
  if (c.seconds > 0)
    s += "<span class=\"seconds\">" + core::formatText("%.2f s", c.seconds) + "</span>";
  s += "</h2>\n";
  if (!c.error.empty())
    s += "<div class=\"error\">could not run: " + htmlEscape(c.error) + "</div>\n";

  const std::string size = sizeAttributes(c.metrics);
  const auto a = imageSrc(c.imageA, options), b = imageSrc(c.imageB, options);
  std::string pictures;
  const auto add = [&](const std::string& rel, const std::optional<std::string>& src,
                       const std::string& caption, const std::string& cls, const std::string& sz) {
    if (!rel.empty()) pictures += figure(src, rel, caption, cls, sz);
  };
  add(c.imageA, a, c.labelA, "a", size);
  add(c.imageB, b, c.labelB, "b", size);
  add(c.heatmap, imageSrc(c.heatmap, options), "heatmap |" + c.labelA + " - " + c.labelB + "|",
      "heatmap", "");
  add(c.signedHeatmap, imageSrc(c.signedHeatmap, options),
      "signed heatmap " + c.labelA + " - " + c.labelB, "signed-heatmap", "");
  add(c.flip, imageSrc(c.flip, options), "ꟻLIP", "flip-map", "");
  if (!pictures.empty()) s += "<div class=\"pictures\">\n" + pictures + "</div>\n";
  // The interactive views on a row of their own, so they line up from case to case.
  pictures.clear();
  if (a && b) {
    const std::string la = htmlEscape(c.labelA), lb = htmlEscape(c.labelB);
    pictures += "<figure class=\"slider\"><div class=\"stage\"><img class=\"bottom\" src=\"" + *b +
                "\" alt=\"" + lb + "\"" + size + "><img class=\"top\" src=\"" + *a + "\" alt=\"" +
                la + "\"" + size +
                "><div class=\"handle\"></div></div><input type=\"range\" min=\"0\" "
                "max=\"100\" value=\"50\" aria-label=\"split\"><figcaption>slider: " +
                la + " left, " + lb + " right (drag)</figcaption></figure>\n";
    pictures +=
        "<figure class=\"flip\" data-showing=\"a\" data-label-a=\"" + la + "\" data-label-b=\"" +
        lb + "\"><div class=\"stage\" tabindex=\"0\" role=\"button\"><img class=\"a\" src=\"" + *a +
        "\" alt=\"" + la + "\"" + size + "><img class=\"b\" src=\"" + *b + "\" alt=\"" + lb + "\"" +
        size + " hidden></div><figcaption>flip (click): showing <span class=\"showing\">" + la +
        "</span></figcaption></figure>\n";
  }
  if (!pictures.empty()) s += "<div class=\"pictures\">\n" + pictures + "</div>\n";

  if (!c.provenance.empty()) {
    s += "<ul class=\"provenance\">\n";
    for (const std::string& line : c.provenance) s += "<li>" + htmlEscape(line) + "</li>\n";
    s += "</ul>\n";
  }

  std::string tables;
  if (c.metrics) {
    tables += metricsTable(*c.metrics) + classesTable(c.metrics->classes);
    if (c.metrics->flip) tables += flipTable(*c.metrics->flip);
  }
  tables += checksTable(c.verdict);
  if (c.error.empty()) tables += toleranceTable(c.tolerance, c.verdict.tightest);
  if (!tables.empty()) s += "<div class=\"tables\">\n" + tables + "</div>\n";

  if (!c.updateCommand.empty())
    s += "<div class=\"update\">Update the golden:<pre><code>" + htmlEscape(c.updateCommand) +
         "</code></pre><button class=\"copy\" type=\"button\">copy</button></div>\n";
  return s + "</section>\n";
}

}  // namespace

std::string htmlReport(const std::string& title, const std::vector<CaseResult>& cases,
                       const HtmlOptions& options) {
  std::vector<const CaseResult*> order;
  for (const CaseResult& c : cases) order.push_back(&c);
  std::stable_sort(order.begin(), order.end(),
                   [](const CaseResult* x, const CaseResult* y) { return rank(*x) < rank(*y); });
  int counts[3] = {0, 0, 0};
  for (const CaseResult* c : order) ++counts[rank(*c)];

  std::string s =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
      htmlEscape(title) + " &mdash; phongdiff</title>\n<style>\n" + assets::kReportCss +
      "</style>\n</head>\n" + "<body>\n<header>\n<h1>" + htmlEscape(title) +
      "</h1>\n<div class=\"summary\">" + "<span class=\"count total\">" +
      std::to_string(cases.size()) + (cases.size() == 1 ? " case" : " cases") + "</span>" +
      "<span class=\"count fail\">" + std::to_string(counts[0]) + " FAIL</span>" +
      "<span class=\"count warn\">" + std::to_string(counts[1]) + " WARN</span>" +
      "<span class=\"count pass\">" + std::to_string(counts[2]) + " PASS</span></div>\n";
  if (order.size() > 1) {
    s += "<ol class=\"toc\">\n";
    for (std::size_t i = 0; i < order.size(); ++i) {
      const std::string word = outcomeName(outcomeOf(*order[i]));
      s += "<li><a href=\"#case-" + std::to_string(i) + "\"><span class=\"verdict " + word + "\">" +
           word + "</span> " + htmlEscape(order[i]->name) + "</a></li>\n";
    }
    s += "</ol>\n";
  }
  s += "</header>\n<main>\n";
  for (std::size_t i = 0; i < order.size(); ++i)
    s += caseSection(*order[i], static_cast<int>(i), options);
  s += "</main>\n<script>\n" + std::string(assets::kReportJs) + "</script>\n</body>\n</html>\n";
  return s;
}

void writeHtmlReport(const std::string& path, const std::string& title,
                     const std::vector<CaseResult>& cases, const HtmlOptions& options) {
  HtmlOptions o = options;
  if (o.imageDir.empty()) o.imageDir = std::filesystem::path(path).parent_path().string();
  core::writeTextFileAtomic(path, htmlReport(title, cases, o));
}

CaseResult caseResultFrom(const std::string& name, const compare::Metrics& metrics,
                          const Verdict& verdict, const Tolerance& tolerance,
                          const CaseImages& images) {
  CaseResult c;
  c.name = name;
  c.verdict = verdict;
  c.tolerance = tolerance;
  c.metrics = metrics;
  c.imageA = images.a;
  c.imageB = images.b;
  c.heatmap = images.heatmap;
  c.signedHeatmap = images.signedHeatmap;
  c.flip = images.flip;
  c.labelA = images.labelA;
  c.labelB = images.labelB;
  return c;
}

CaseResult comparisonCase(const std::string& name, const compare::Comparison& comparison,
                          const core::Image& a, const core::Image& b, const Tolerance& tolerance,
                          const CaseImages& images, double seconds) {
  CaseResult c = caseResultFrom(name, comparison.metrics, judge(comparison, a, b, tolerance),
                                tolerance, images);
  c.seconds = seconds;
  return c;
}

}  // namespace phongdiff::report
