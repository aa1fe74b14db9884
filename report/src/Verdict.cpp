#include "phongdiff/report/Verdict.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "PositionDeviation.hpp"
#include "phongdiff/compare/EdgeMask.hpp"
#include "phongdiff/core/TextFormat.hpp"

namespace phongdiff::report {

namespace {

using nlohmann::json;

std::string number(double v, int digits = 3) {
  return core::formatText("%.*g", digits, v);
}

// Value and limit with as many digits as it takes to print two different numbers
// differently ("0.0117 > 0.0117" would say nothing), `unit` after each.
std::pair<std::string, std::string> shown(double value, double limit, const char* unit = "") {
  for (int digits = 3;; ++digits) {
    const std::string v = number(value, digits), l = number(limit, digits);
    if (v != l || value == limit || digits >= 17) return {v + unit, l + unit};
  }
}

const char* atMostSign(double value, double limit) {
  return value <= limit ? " <= " : " > ";
}

json finiteOrNull(double v) {
  return std::isfinite(v) ? json(v) : json();
}

// The pixels the pixel-count checks look at: all, or those the edge tolerance keeps.
struct PixelSet {
  std::vector<std::uint8_t> excluded;  // empty: none excluded
  long pixels = 0;

  bool counts(std::size_t i) const { return excluded.empty() || !excluded[i]; }
};

// Left out of every pixel count, as of the over-threshold count (CompareOptions::ignoreAa).
bool antiAliased(const compare::ErrorMap& map, std::size_t i) {
  return map.antiAliasing && (map.flags[i] & compare::ErrorMap::kAntiAliased);
}

long countAbove(const compare::ErrorMap& map, const PixelSet& set, double threshold) {
  long n = 0;
  for (std::size_t i = 0; i < map.error.size(); ++i)
    if (set.counts(i) && double(map.error[i]) > threshold && !antiAliased(map, i)) ++n;
  return n;
}

double percentOf(long n, long pixels) {
  return pixels > 0 ? 100.0 * double(n) / pixels : 0.0;
}

Check atMost(const std::string& name, double value, double limit, std::string text) {
  Check c;
  c.name = name;
  c.value = value;
  c.limit = limit;
  c.pass = value <= limit;
  c.text = std::move(text);
  return c;
}

}  // namespace

const char* outcomeName(Outcome o) {
  switch (o) {
    case Outcome::Pass:
      return "PASS";
    case Outcome::Warn:
      return "WARN";
    case Outcome::Fail:
      return "FAIL";
  }
  return "?";
}

bool judgeReadsPixels(const Tolerance& t) {
  return t.edgeTolerancePx > 0 || t.positionRadius.has_value();
}

Verdict judge(const compare::Comparison& c, const core::Image& a, const core::Image& b,
              const Tolerance& t) {
  const compare::Metrics& m = c.metrics;
  const std::size_t n = static_cast<std::size_t>(a.width) * a.height;
  if (b.width != a.width || b.height != a.height || m.width != a.width || m.height != a.height ||
      c.errors.error.size() != n)
    throw std::invalid_argument("judge: the comparison is not of these two images");
  if (judgeReadsPixels(t) && (a.rgba.size() != 4 * n || b.rgba.size() != 4 * n))
    throw std::invalid_argument("judge: the tolerance needs the images' pixels");
  if (t.edgeTolerancePx > 0 && m.edgeTolerancePx != t.edgeTolerancePx)
    throw std::invalid_argument("judge: the comparison was made with edge tolerance " +
                                std::to_string(m.edgeTolerancePx) + " px, the tolerance asks " +
                                std::to_string(t.edgeTolerancePx) + " px");
  const bool edge = t.edgeTolerancePx > 0;
  const compare::Figures& f = edge ? m.tolerant : m.all;
  PixelSet set;
  if (edge) set.excluded = compare::edgeExclusionMask(a, b, t.edgeTolerancePx);
  set.pixels = static_cast<long>(n) -
               (edge ? std::count(set.excluded.begin(), set.excluded.end(), std::uint8_t{1}) : 0);

  Verdict v;
  v.preset = t.preset;
  Tolerance tight = t;  // tightened field by field below
  tight.preset.clear();

  {
    const double bad = double(m.all.nonFinite);
    v.checks.push_back(atMost(
        "non_finite", bad, 0.0,
        bad > 0 ? std::to_string(m.all.nonFinite) + " non-finite pixels" : "no non-finite pixels"));
  }
  if (t.fail) {
    const double p = percentOf(countAbove(c.errors, set, *t.fail), set.pixels);
    v.checks.push_back(atMost("failpercent", p, t.failpercent,
                              shown(p, t.failpercent, "%").first + " of pixels above " +
                                  number(*t.fail) + atMostSign(p, t.failpercent) +
                                  shown(p, t.failpercent, "%").second));
    tight.failpercent = p;
  }
  if (t.hardfail) {
    const double e = f.maxAbsError;
    v.checks.push_back(atMost("hardfail", e, *t.hardfail,
                              "max error " + shown(e, *t.hardfail).first +
                                  atMostSign(e, *t.hardfail) + shown(e, *t.hardfail).second +
                                  " (hardfail)"));
    tight.hardfail = e;
  }
  if (t.warn) {
    const double p = percentOf(countAbove(c.errors, set, *t.warn), set.pixels);
    Check w =
        atMost("warnpercent", p, t.warnpercent,
               shown(p, t.warnpercent, "%").first + " of pixels above " + number(*t.warn) +
                   atMostSign(p, t.warnpercent) + shown(p, t.warnpercent, "%").second + " (warn)");
    w.warnOnly = true;
    v.checks.push_back(w);
    tight.warnpercent = p;
  }
  if (t.maxBadPixels) {
    const long bad = countAbove(c.errors, set, t.badThreshold);
    const double limit = double(*t.maxBadPixels);
    v.checks.push_back(atMost("max_bad_pixels", double(bad), limit,
                              std::to_string(bad) + " pixels above " + number(t.badThreshold) +
                                  atMostSign(double(bad), limit) +
                                  std::to_string(*t.maxBadPixels)));
    tight.maxBadPixels = bad;
  }
  if (t.positionRadius) {
    const int r = *t.positionRadius;
    const long bad = countPositionDeviationFailures(a, b, r, t.positionThreshold, set.excluded);
    v.checks.push_back(atMost("position_deviation", double(bad), 0.0,
                              std::to_string(bad) + " pixels without a match within " +
                                  std::to_string(r) + " px and " + number(t.positionThreshold) +
                                  atMostSign(double(bad), 0.0) + "0"));
    // The smallest radius that still passes; the set one when none passes.
    if (bad == 0)
      for (int smaller = 0; smaller < r; ++smaller)
        if (countPositionDeviationFailures(a, b, smaller, t.positionThreshold, set.excluded) == 0) {
          tight.positionRadius = smaller;
          break;
        }
  }
  if (t.minPsnrDb) {
    Check p;
    p.name = "min_psnr_db";
    p.atLeast = true;
    p.value = f.psnrDb ? *f.psnrDb : std::numeric_limits<double>::infinity();
    p.limit = *t.minPsnrDb;
    p.pass = p.value >= p.limit;
    const auto [value, limit] = shown(p.value, p.limit, " dB");
    p.text = (f.psnrDb ? "PSNR " + value : std::string("PSNR inf (MSE 0)")) +
             (p.pass ? " >= " : " < ") + limit;
    v.checks.push_back(p);
    if (f.psnrDb) tight.minPsnrDb = *f.psnrDb;
  }
  if (t.maxError) {
    const double e = f.maxAbsError;
    v.checks.push_back(atMost("max_error", e, *t.maxError,
                              "max error " + shown(e, *t.maxError).first +
                                  atMostSign(e, *t.maxError) + shown(e, *t.maxError).second));
    tight.maxError = e;
  }
  if (t.maxCoverageMismatch) {
    const long covered = std::max(m.coveredA, m.coveredB);
    const double frac = covered ? double(m.all.coverageMismatch) / double(covered) : 0.0;
    const double limit = *t.maxCoverageMismatch;
    v.checks.push_back(atMost("max_coverage_mismatch", frac, limit,
                              "coverage mismatch " + shown(100 * frac, 100 * limit, "%").first +
                                  atMostSign(frac, limit) +
                                  shown(100 * frac, 100 * limit, "%").second));
    tight.maxCoverageMismatch = frac;
  }

  if (t.needsFlip() && !m.flip)
    throw std::invalid_argument("judge: the tolerance has a FLIP limit, the comparison no FLIP");
  if (t.maxFlipMean) {
    const double mean = m.flip->mean, limit = *t.maxFlipMean;
    v.checks.push_back(atMost("max_flip_mean", mean, limit,
                              "ꟻLIP mean " + shown(mean, limit).first + atMostSign(mean, limit) +
                                  shown(mean, limit).second));
    tight.maxFlipMean = mean;
  }
  if (t.maxFlipMax) {
    const double largest = m.flip->max, limit = *t.maxFlipMax;
    v.checks.push_back(atMost("max_flip_max", largest, limit,
                              "ꟻLIP max " + shown(largest, limit).first +
                                  atMostSign(largest, limit) + shown(largest, limit).second));
    tight.maxFlipMax = largest;
  }

  bool failed = false, warned = false;
  for (const Check& k : v.checks) {
    if (k.pass) continue;
    (k.warnOnly ? warned : failed) = true;
  }
  v.outcome = failed ? Outcome::Fail : warned ? Outcome::Warn : Outcome::Pass;
  v.tightest = tight.toJson();
  return v;
}

std::vector<std::string> Verdict::summaryLines() const {
  // The failed checks (the warn checks on WARN), or on a pass every check with its margin;
  // "no non-finite pixels" only when there is nothing else to say.
  std::string shown;
  for (const Check& k : checks) {
    const bool failedHere = !k.pass && (outcome == Outcome::Fail ? !k.warnOnly : true);
    if (outcome != Outcome::Pass && !failedHere) continue;
    if (outcome == Outcome::Pass && k.name == "non_finite" && checks.size() > 1) continue;
    shown += (shown.empty() ? "" : "; ") + k.text;
  }
  std::vector<std::string> lines{"  " + std::string(outcomeName(outcome)) + " (" +
                                 (preset.empty() ? "custom" : preset) + "): " + shown};
  if (outcome == Outcome::Fail) return lines;
  // The limits a tolerance sets, by the Tolerance key that tightest gives for them.
  static const std::pair<const char*, const char*> kTightened[] = {
      {"failpercent", "failpercent"},
      {"hardfail", "hardfail"},
      {"warnpercent", "warnpercent"},
      {"max_bad_pixels", "max_bad_pixels"},
      {"position_deviation", "position_radius"},
      {"min_psnr_db", "min_psnr_db"},
      {"max_error", "max_error"},
      {"max_coverage_mismatch", "max_coverage_mismatch"},
      {"max_flip_mean", "max_flip_mean"},
      {"max_flip_max", "max_flip_max"}};
  std::string tighter;
  for (const Check& k : checks)
    for (const auto& [check, key] : kTightened) {
      if (k.name != check || !tightest.contains(key) || !tightest[key].is_number()) continue;
      const double value = tightest[key].get<double>();
      const bool isPercent = k.name == "failpercent" || k.name == "warnpercent";
      tighter += (tighter.empty() ? "" : ", ") + std::string(key) + " " + number(value, 4) +
                 (isPercent ? "%" : "");
    }
  if (!tighter.empty()) lines.push_back("  could be tightened to: " + tighter);
  return lines;
}

json Verdict::toJson() const {
  json list = json::array();
  for (const Check& k : checks)
    list.push_back({{"name", k.name},
                    {"value", finiteOrNull(k.value)},
                    {"limit", finiteOrNull(k.limit)},
                    {"margin", finiteOrNull(k.margin())},
                    {"pass", k.pass},
                    {"warn_only", k.warnOnly},
                    {"text", k.text}});
  return json{{"outcome", outcomeName(outcome)},
              {"preset", preset.empty() ? json() : json(preset)},
              {"checks", list},
              {"tightest", tightest}};
}

}  // namespace phongdiff::report
