#include "HtmlTables.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "HtmlText.hpp"
#include "phongdiff/core/TextFormat.hpp"

namespace phongdiff::report {

namespace {

using core::formatText;
using nlohmann::json;

constexpr const char* kNone = "&mdash;";

std::string num(double v, const char* fmt = "%.4g") {
  return formatText(fmt, v);
}

std::string count(long v) {
  return formatText("%.0f", static_cast<double>(v));
}

// PSNR: none means mse = 0 (identical colours), which is best shown as infinity.
std::string psnr(const std::optional<double>& db) {
  return db ? formatText("%.2f dB", *db) : std::string("&infin; (mse 0)");
}

// " at (x, y, G)" for the largest error of a set that has one.
std::string where(const compare::Figures& f) {
  if (f.maxAbsErrorChannel < 0) return "";
  static const char* kChannels[] = {"R", "G", "B"};
  std::string s =
      " at (" + formatText("%d", f.maxAbsErrorX) + ", " + formatText("%d", f.maxAbsErrorY);
  if (f.maxAbsErrorChannel < 3) s += std::string(", ") + kChannels[f.maxAbsErrorChannel];
  return s + ")";
}

std::string row(const std::string& key, const std::string& value) {
  return "<tr><th>" + key + "</th><td class=\"num\">" + value + "</td></tr>\n";
}

// A check's value may be infinite (the PSNR of equal colours).
std::string figure6(double v) {
  if (std::isnan(v)) return kNone;
  if (std::isinf(v)) return v > 0 ? "&infin;" : "-&infin;";
  return num(v, "%.6g");
}

std::string jsonText(const json& v) {
  if (v.is_string()) return htmlEscape(v.get<std::string>());
  if (v.is_number_float()) return num(v.get<double>(), "%.6g");
  return htmlEscape(v.dump());
}

const json* find(const json& j, const std::string& key) {
  if (!j.is_object()) return nullptr;
  const auto it = j.find(key);
  return it == j.end() ? nullptr : &*it;
}

}  // namespace

std::string metricsTable(const compare::Metrics& m) {
  std::string s = "<table class=\"metrics\"><caption>Metrics</caption>\n";
  s += row("PSNR", psnr(m.all.psnrDb));
  s += row("max error", num(m.all.maxAbsError) + where(m.all));
  s += row("mean error", num(m.all.meanAbsError));
  s += row("RMSE", num(m.all.rmse));
  s += row("SSIM", m.ssim ? num(*m.ssim, "%.5f") : kNone);
  s += row("coverage mismatch", count(m.all.coverageMismatch) + " (covered " + count(m.coveredA) +
                                    " / " + count(m.coveredB) + ")");
  s += row("non-finite pixels", count(m.all.nonFinite));
  if (m.edgeTolerancePx > 0) {
    s += row("edge tolerance", formatText("%d px", m.edgeTolerancePx) + ", " +
                                   count(m.excludedPixels) + " pixels excluded");
    s += row("PSNR (tolerant)", psnr(m.tolerant.psnrDb));
    s += row("max error (tolerant)", num(m.tolerant.maxAbsError) + where(m.tolerant));
    s += row("coverage mismatch (tolerant)", count(m.tolerant.coverageMismatch));
  }
  s += row("size", formatText("%d", m.width) + " &times; " + formatText("%d", m.height));
  s += row("identical", m.identical ? "yes" : "no");
  return s + "</table>\n";
}

std::string classesTable(const compare::DifferenceClasses& c) {
  std::string s =
      "<table class=\"classes\"><caption>Differences by cause</caption>\n"
      "<tr><th>class</th><th>pixels</th><th>PSNR</th><th>max error</th></tr>\n";
  const std::pair<const char*, const compare::Figures*> classes[] = {
      {"coverage", &c.coverage},
      {"visibility", c.ids ? &c.visibility : nullptr},
      {"shading", &c.shading},
      {"quantization", &c.quantization},
      {"background", &c.background},
      {"equal", &c.equal},
      {"same_triangle", c.ids ? &c.sameTriangle : nullptr}};
  for (const auto& [name, f] : classes) {
    s += std::string("<tr><th>") + name + "</th>";
    if (f == nullptr) {
      s += "<td colspan=\"3\">n/a (no ids)</td></tr>\n";
      continue;
    }
    if (f->pixels == 0) {  // no pixel of this class: no figures to give
      s += "<td class=\"num\">0</td><td class=\"num\">" + std::string(kNone) +
           "</td><td class=\"num\">" + kNone + "</td></tr>\n";
      continue;
    }
    s += "<td class=\"num\">" + count(f->pixels) + "</td><td class=\"num\">" + psnr(f->psnrDb) +
         "</td><td class=\"num\">" + num(f->maxAbsError) + where(*f) + "</td></tr>\n";
  }
  s += "</table>\n";
  // Beside the table, not in it, so that a long note does not widen it.
  if (!c.ids)
    s += "<p class=\"note\">" + htmlEscape(compare::DifferenceClasses::kNoIdsNote) + "</p>\n";
  return "<div>" + s + "</div>\n";
}

std::string flipTable(const compare::FlipFigures& f) {
  std::string mode = f.mode == compare::FlipMode::Hdr ? "HDR-FLIP" : "LDR-FLIP";
  if (f.exposures) {
    mode += std::string(", ") + compare::toneMapperName(f.toneMapper);
    mode += f.exposures->count > 0
                ? formatText(", %d exposures %.4g to %.4g", f.exposures->count,
                             static_cast<double>(f.exposures->start),
                             static_cast<double>(f.exposures->stop))
                : std::string(", no exposure (the reference's median luminance is not positive)");
  }
  std::string s = "<table class=\"flip\"><caption>&#xA7FB;LIP</caption>\n";
  s += row("mode", htmlEscape(mode));
  s += row("pixels per degree", num(f.ppd, "%.2f"));
  s += row("mean", num(f.mean, "%.6f"));
  s += row("weighted median", num(f.weightedMedian, "%.6f"));
  s += row("weighted quartiles", num(f.weightedQ1, "%.6f") + " / " + num(f.weightedQ3, "%.6f"));
  s += row("min / max", num(f.min, "%.6f") + " / " + num(f.max, "%.6f"));
  return s + "</table>\n";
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

// A companion number (failpercent, ...) is shown only with the limit it qualifies.
std::string toleranceTable(const Tolerance& t, const json& tightest) {
  const json applied = t.toJson();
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
      {"edge_tolerance_px", ""},
      {"max_flip_mean", ""},
      {"max_flip_max", ""}};
  std::vector<std::string> keys;
  for (const auto& [key, companionOf] : kOrder) {
    const json* v = find(applied, key);
    if (v == nullptr || v->is_null()) continue;
    if (!companionOf.empty()) {
      const json* base = find(applied, companionOf);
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
      const json* tight = find(tightest, key);
      s += "<td class=\"num\">" +
           (tight == nullptr || tight->is_null() ? std::string(kNone) : jsonText(*tight)) + "</td>";
    }
    s += "</tr>\n";
  }
  if (keys.empty()) s += "<tr><td colspan=\"3\">no limits set</td></tr>\n";
  return s + "</table>\n";
}

}  // namespace phongdiff::report
