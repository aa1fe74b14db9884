#include "phongdiff/report/HtmlReport.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>

#include "HtmlText.hpp"
#include "phongdiff/core/AtomicFile.hpp"
#include "phongdiff/core/TextFormat.hpp"

namespace phongdiff::report {

namespace {

using nlohmann::json;

// Inline so the one file works offline and from a CI artifact (no CDN, no web font).
constexpr const char* kStyle = R"CSS(
body { font: 14px/1.4 system-ui, sans-serif; margin: 1.5em; color: #222; background: #fafafa; }
h1 { margin: 0 0 .3em; font-size: 1.5em; }
h2 { font-size: 1.2em; margin: 0 0 .6em; display: flex; gap: .6em; align-items: baseline; flex-wrap: wrap; }
.summary { display: flex; gap: 1em; flex-wrap: wrap; margin: .5em 0 1em; }
.count { padding: .3em .8em; border-radius: 4px; background: #eee; font-weight: 600; }
.count.fail { background: #fbd5d5; color: #8b0000; }
.count.warn { background: #fdebc8; color: #7a4b00; }
.count.pass { background: #d4f0d4; color: #115511; }
.toc { columns: 3 16em; margin: 0 0 1.5em; padding-left: 1.2em; }
.case { background: #fff; border: 1px solid #ddd; border-left: 6px solid #999; border-radius: 4px;
        padding: 1em; margin: 0 0 1.5em; }
.case.FAIL { border-left-color: #c62828; }
.case.WARN { border-left-color: #ef9a00; }
.case.PASS { border-left-color: #2e7d32; }
.verdict { font-weight: 700; padding: .1em .5em; border-radius: 3px; color: #fff; }
.verdict.FAIL { background: #c62828; }
.verdict.WARN { background: #ef9a00; }
.verdict.PASS { background: #2e7d32; }
.name { font-family: ui-monospace, monospace; word-break: break-all; }
.seconds { color: #777; font-weight: normal; font-size: .85em; }
.error { background: #fdecea; border: 1px solid #f5c2c0; padding: .6em; white-space: pre-wrap;
         font-family: ui-monospace, monospace; }
.pictures { display: flex; flex-wrap: wrap; gap: 1em; align-items: flex-start; margin: .5em 0; }
figure { margin: 0; }
figcaption { font-size: .85em; color: #555; margin-top: .2em; }
img { image-rendering: pixelated; image-rendering: crisp-edges; max-width: 100%;
      height: auto; display: block; background: #ccc; }
.missing { padding: 2em 1em; background: #eee; color: #777; border: 1px dashed #bbb; }
.stage { position: relative; display: inline-block; cursor: ew-resize; user-select: none;
         touch-action: none; }
.stage img.top { position: absolute; left: 0; top: 0; }
.handle { position: absolute; top: 0; bottom: 0; width: 2px; margin-left: -1px;
          background: #fff; box-shadow: 0 0 2px #000; pointer-events: none; }
/* The captions wrap to the picture's width; the pictures keep their zoomed size. */
.slider, .flip { width: min-content; }
.slider img, .flip img { max-width: none; }
.slider input { width: 100%; display: block; margin: .3em 0 0; }
.flip .stage { cursor: pointer; }
.flip img[hidden] { display: none; }
.tables { display: flex; flex-wrap: wrap; gap: 1.5em; align-items: flex-start; }
table { border-collapse: collapse; margin: .5em 0; }
.note { max-width: 30em; color: #555; font-size: .9em; margin: .2em 0; }
caption { text-align: left; font-weight: 600; padding-bottom: .2em; }
th, td { border: 1px solid #ddd; padding: .2em .6em; text-align: left; vertical-align: top; }
th { background: #f3f3f3; font-weight: 600; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
td.ok { color: #2e7d32; font-weight: 600; }
td.bad { color: #c62828; font-weight: 600; }
td.warnonly { color: #ef9a00; font-weight: 600; }
.update { margin-top: .8em; }
.update pre { background: #272822; color: #f8f8f2; padding: .6em; overflow-x: auto; margin: .3em 0;
              user-select: all; }
)CSS";

// Slider: the top image (A) is clipped to the left of the split; the split follows the
// range input and a drag on the picture. Flip: a click shows the other image.
// The query hooks ?split=N and ?flip let a headless browser test see the scripts act.
constexpr const char* kScript = R"JS(
(function () {
  var query = new URLSearchParams(location.search);
  function setSplit(slider, v) {
    v = Math.max(0, Math.min(100, Number(v) || 0));
    slider.querySelector('img.top').style.clipPath = 'inset(0 ' + (100 - v) + '% 0 0)';
    slider.querySelector('.handle').style.left = v + '%';
    slider.querySelector('input').value = v;
    slider.dataset.split = String(v);
  }
  document.querySelectorAll('.slider').forEach(function (slider) {
    var stage = slider.querySelector('.stage');
    var input = slider.querySelector('input');
    var dragging = false;
    function follow(e) {
      var r = stage.getBoundingClientRect();
      if (r.width > 0) setSplit(slider, (e.clientX - r.left) / r.width * 100);
    }
    input.addEventListener('input', function () { setSplit(slider, input.value); });
    stage.addEventListener('pointerdown', function (e) {
      dragging = true;
      stage.setPointerCapture(e.pointerId);
      follow(e);
    });
    stage.addEventListener('pointermove', function (e) { if (dragging) follow(e); });
    stage.addEventListener('pointerup', function () { dragging = false; });
    setSplit(slider, query.has('split') ? query.get('split') : 50);
  });
  function flip(f) {
    var showB = f.dataset.showing === 'a';
    f.dataset.showing = showB ? 'b' : 'a';
    f.querySelector('img.a').hidden = showB;
    f.querySelector('img.b').hidden = !showB;
    f.querySelector('.showing').textContent = showB ? f.dataset.labelB : f.dataset.labelA;
  }
  document.querySelectorAll('.flip').forEach(function (f) {
    var stage = f.querySelector('.stage');
    stage.addEventListener('click', function () { flip(f); });
    stage.addEventListener('keydown', function (e) {
      if (e.key === ' ' || e.key === 'Enter') { e.preventDefault(); flip(f); }
    });
    if (query.has('flip')) flip(f);
  });
  document.querySelectorAll('button.copy').forEach(function (b) {
    b.addEventListener('click', function () {
      var text = b.parentNode.querySelector('pre').textContent;
      var done = function () { b.textContent = 'copied'; };
      if (navigator.clipboard) {
        navigator.clipboard.writeText(text).then(done, function () {});
      } else {
        var range = document.createRange();
        range.selectNodeContents(b.parentNode.querySelector('pre'));
        getSelection().removeAllRanges();
        getSelection().addRange(range);
      }
    });
  });
  // How many pictures the browser could not decode: a test hook, and a hint in devtools.
  window.addEventListener('load', function () {
    var broken = 0;
    document.querySelectorAll('img').forEach(function (img) {
      if (!img.complete || img.naturalWidth === 0) broken++;
    });
    document.documentElement.dataset.brokenImages = String(broken);
  });
  document.documentElement.dataset.scripts = 'ran';
})();
)JS";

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

// The value at a dotted path of a JSON object, or nullptr when a step is missing.
const json* at(const json& j, const std::string& path) {
  const json* node = &j;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = std::min(path.find('.', start), path.size());
    const std::string key = path.substr(start, dot - start);
    if (!node->is_object()) return nullptr;
    const auto it = node->find(key);
    if (it == node->end()) return nullptr;
    node = &*it;
    start = dot + 1;
  }
  return node;
}

std::optional<double> number(const json& j, const std::string& path) {
  const json* v = at(j, path);
  if (v == nullptr || !v->is_number()) return std::nullopt;
  return v->get<double>();
}

constexpr const char* kNone = "&mdash;";

std::string num(const std::optional<double>& v, const char* fmt = "%.4g") {
  return v ? core::formatText(fmt, *v) : kNone;
}

std::string count(const std::optional<double>& v) {
  return num(v, "%.0f");
}

// PSNR: null means mse = 0 (identical colours), which is best shown as infinity.
std::string psnr(const json& m, const std::string& prefix) {
  const json* v = at(m, prefix + "psnr_db");
  if (v == nullptr) return kNone;
  if (v->is_null()) return "&infin; (mse 0)";
  return v->is_number() ? core::formatText("%.2f dB", v->get<double>()) : kNone;
}

std::string where(const json& m, const std::string& prefix) {
  const auto x = number(m, prefix + "max_abs_error_at.x");
  const auto y = number(m, prefix + "max_abs_error_at.y");
  if (!x || !y) return "";
  static const char* kChannels[] = {"R", "G", "B"};
  const auto c = number(m, prefix + "max_abs_error_at.channel");
  std::string s = " at (" + core::formatText("%.0f", *x) + ", " + core::formatText("%.0f", *y);
  if (c && *c >= 0 && *c < 3) s += std::string(", ") + kChannels[static_cast<int>(*c)];
  return s + ")";
}

std::string row(const std::string& key, const std::string& value) {
  return "<tr><th>" + key + "</th><td class=\"num\">" + value + "</td></tr>\n";
}

std::string metricsTable(const json& m) {
  std::string s = "<table class=\"metrics\"><caption>Metrics</caption>\n";
  s += row("PSNR", psnr(m, ""));
  s += row("max error", num(number(m, "max_abs_error")) + where(m, ""));
  s += row("mean error", num(number(m, "mean_abs_error")));
  s += row("RMSE", num(number(m, "rmse")));
  s += row("SSIM", num(number(m, "ssim"), "%.5f"));
  std::string coverage = count(number(m, "coverage_mismatch"));
  if (number(m, "covered_a") || number(m, "covered_b"))
    coverage +=
        " (covered " + count(number(m, "covered_a")) + " / " + count(number(m, "covered_b")) + ")";
  s += row("coverage mismatch", coverage);
  s += row("non-finite pixels", count(number(m, "non_finite")));
  if (const auto px = number(m, "edge_tolerance_px"); px && *px > 0) {
    s += row("edge tolerance", core::formatText("%.0f px", *px) + ", " +
                                   count(number(m, "excluded_pixels")) + " pixels excluded");
    s += row("PSNR (tolerant)", psnr(m, "tolerant."));
    s += row("max error (tolerant)",
             num(number(m, "tolerant.max_abs_error")) + where(m, "tolerant."));
    s += row("coverage mismatch (tolerant)", count(number(m, "tolerant.coverage_mismatch")));
  }
  if (const auto w = number(m, "width"), h = number(m, "height"); w && h)
    s += row("size", core::formatText("%.0f", *w) + " &times; " + core::formatText("%.0f", *h));
  if (const json* id = at(m, "identical"); id != nullptr && id->is_boolean())
    s += row("identical", id->get<bool>() ? "yes" : "no");
  return s + "</table>\n";
}

std::string classesTable(const json& m) {
  const json* classes = at(m, "classes");
  if (classes == nullptr || !classes->is_object()) return "";
  std::string s =
      "<table class=\"classes\"><caption>Differences by cause</caption>\n"
      "<tr><th>class</th><th>pixels</th><th>PSNR</th><th>max error</th></tr>\n";
  for (const char* name : {"coverage", "visibility", "shading", "quantization", "background",
                           "equal", "same_triangle"}) {
    const json* c = at(*classes, name);
    if (c == nullptr) continue;
    s += std::string("<tr><th>") + name + "</th>";
    if (c->is_null()) {
      s += "<td colspan=\"3\">n/a (no ids)</td></tr>\n";
      continue;
    }
    const std::string pixels = count(number(*c, "pixels"));
    if (number(*c, "pixels") == 0.0) {  // no pixel of this class: no figures to give
      s += "<td class=\"num\">0</td><td class=\"num\">" + std::string(kNone) +
           "</td><td class=\"num\">" + kNone + "</td></tr>\n";
      continue;
    }
    s += "<td class=\"num\">" + pixels + "</td><td class=\"num\">" + psnr(*c, "") +
         "</td><td class=\"num\">" + num(number(*c, "max_abs_error")) + where(*c, "") +
         "</td></tr>\n";
  }
  s += "</table>\n";
  // Beside the table, not in it, so that a long note does not widen it.
  if (const json* note = at(*classes, "note"); note != nullptr && note->is_string())
    s += "<p class=\"note\">" + htmlEscape(note->get<std::string>()) + "</p>\n";
  return "<div>" + s + "</div>\n";
}

// A check's value may be infinite (the PSNR of equal colours).
std::string figure6(double v) {
  if (std::isnan(v)) return kNone;
  if (std::isinf(v)) return v > 0 ? "&infin;" : "-&infin;";
  return core::formatText("%.6g", v);
}

std::string checksTable(const Verdict& v) {
  if (v.checks.empty()) return "";
  std::string s =
      "<table class=\"checks\"><caption>Checks</caption>\n"
      "<tr><th>check</th><th>value</th><th>limit</th><th>result</th><th></th></tr>\n";
  for (const Check& c : v.checks) {
    const char* cls = c.pass ? "ok" : c.warnOnly ? "warnonly" : "bad";
    const char* word = c.pass ? "pass" : c.warnOnly ? "warn" : "fail";
    s += "<tr><th>" + htmlEscape(c.name) + "</th><td class=\"num\">" + figure6(c.value) +
         "</td><td class=\"num\">" + (c.atLeast ? "&ge; " : "&le; ") + figure6(c.limit) +
         "</td><td class=\"" + cls + "\">" + word + "</td><td>" + htmlEscape(c.text) +
         "</td></tr>\n";
  }
  return s + "</table>\n";
}

std::string jsonText(const json& v) {
  if (v.is_string()) return htmlEscape(v.get<std::string>());
  if (v.is_number_float()) return core::formatText("%.6g", v.get<double>());
  return htmlEscape(v.dump());
}

// The tolerance that was applied, and beside it the tightest one that would still pass.
// A companion number (failpercent, ...) is shown only with the limit it qualifies.
std::string toleranceTable(const Tolerance& t, const json& tightest) {
  const json applied = t.toJson();
  if (!applied.is_object()) return "";
  static const std::vector<std::pair<std::string, std::string>> kOrder = {
      {"fail", ""},
      {"failpercent", "fail"},
      {"hardfail", ""},
      {"warn", ""},
      {"warnpercent", "warn"},
      {"max_bad_pixels", ""},
      {"bad_threshold", "max_bad_pixels"},
      {"position_radius", ""},
      {"position_threshold", "position_radius"},
      {"min_psnr_db", ""},
      {"max_error", ""},
      {"max_coverage_mismatch", ""},
      {"edge_tolerance_px", ""}};
  std::vector<std::string> keys;
  for (const auto& [key, companionOf] : kOrder) {
    const json* v = at(applied, key);
    if (v == nullptr || v->is_null()) continue;
    if (!companionOf.empty()) {
      const json* base = at(applied, companionOf);
      if (base == nullptr || base->is_null()) continue;
    }
    if (key == "edge_tolerance_px" && v->is_number() && v->get<double>() <= 0) continue;
    keys.push_back(key);
  }
  for (auto it = applied.begin(); it != applied.end(); ++it) {  // fields added after this table
    // An iterator, not a structured binding: clang 14 cannot capture one in the lambda.
    const std::string& key = it.key();
    const bool known =
        std::any_of(kOrder.begin(), kOrder.end(), [&](const auto& k) { return k.first == key; });
    if (!known && key != "preset" && !it.value().is_null()) keys.push_back(key);
  }
  const bool withTightest = tightest.is_object() && !tightest.empty();
  std::string s = "<table class=\"tolerance\"><caption>Tolerance";
  if (!t.preset.empty()) s += " (" + htmlEscape(t.preset) + ")";
  s += "</caption>\n<tr><th>limit</th><th>applied</th>";
  if (withTightest) s += "<th>tightest passing</th>";
  s += "</tr>\n";
  for (const std::string& key : keys) {
    s += "<tr><th>" + htmlEscape(key) + "</th><td class=\"num\">" + jsonText(applied.at(key)) +
         "</td>";
    if (withTightest) {
      const json* tight = at(tightest, key);
      s += "<td class=\"num\">" +
           (tight == nullptr || tight->is_null() ? std::string(kNone) : jsonText(*tight)) + "</td>";
    }
    s += "</tr>\n";
  }
  if (keys.empty()) s += "<tr><td colspan=\"3\">no limits set</td></tr>\n";
  return s + "</table>\n";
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
std::string sizeAttributes(const json& m) {
  const auto w = number(m, "width"), h = number(m, "height");
  if (!w || !h || *w <= 0 || *h <= 0) return "";
  const int zoom = std::max(1, static_cast<int>(256 / std::max(*w, *h)));
  return " width=\"" + core::formatText("%.0f", *w * zoom) + "\" height=\"" +
         core::formatText("%.0f", *h * zoom) + "\"";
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

  std::string tables;
  if (c.metrics.is_object()) tables += metricsTable(c.metrics) + classesTable(c.metrics);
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
      htmlEscape(title) + " &mdash; phongdiff</title>\n<style>" + kStyle + "</style>\n</head>\n" +
      "<body>\n<header>\n<h1>" + htmlEscape(title) + "</h1>\n<div class=\"summary\">" +
      "<span class=\"count total\">" + std::to_string(cases.size()) +
      (cases.size() == 1 ? " case" : " cases") + "</span>" + "<span class=\"count fail\">" +
      std::to_string(counts[0]) + " FAIL</span>" + "<span class=\"count warn\">" +
      std::to_string(counts[1]) + " WARN</span>" + "<span class=\"count pass\">" +
      std::to_string(counts[2]) + " PASS</span></div>\n";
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
  s += "</main>\n<script>" + std::string(kScript) + "</script>\n</body>\n</html>\n";
  return s;
}

void writeHtmlReport(const std::string& path, const std::string& title,
                     const std::vector<CaseResult>& cases, const HtmlOptions& options) {
  HtmlOptions o = options;
  if (o.imageDir.empty()) o.imageDir = std::filesystem::path(path).parent_path().string();
  core::writeTextFileAtomic(path, htmlReport(title, cases, o));
}

CaseResult caseResultFrom(const std::string& name, const nlohmann::json& metrics,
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
  c.labelA = images.labelA;
  c.labelB = images.labelB;
  return c;
}

CaseResult comparisonCase(const std::string& name, const compare::Comparison& comparison,
                          const core::Image& a, const core::Image& b, const Tolerance& tolerance,
                          const CaseImages& images, double seconds) {
  CaseResult c = caseResultFrom(name, comparison.toJson(), judge(comparison, a, b, tolerance),
                                tolerance, images);
  c.seconds = seconds;
  return c;
}

}  // namespace phongdiff::report
