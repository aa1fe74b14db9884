#include "phongdiff/report/Tolerance.hpp"

#include <cmath>
#include <functional>
#include <map>

#include "phongdiff/core/InputError.hpp"

namespace phongdiff::report {

namespace {

using core::InputError;
using nlohmann::json;

template <typename T>
json optionalJson(const std::optional<T>& v) {
  return v ? json(*v) : json();
}

std::string knownPresets() {
  std::string names;
  const auto& all = presetNames();
  for (std::size_t i = 0; i < all.size(); ++i)
    names += (i == 0 ? "" : i + 1 == all.size() ? " or " : ", ") + all[i];
  return names;
}

// Reads the fields of one JSON object into a Tolerance; each reader names its key.
class FieldReader {
 public:
  FieldReader(const std::string& where, const std::string& key, const json& value)
      : where_(where), key_(key), value_(value) {}

  bool isNull() const { return value_.is_null(); }

  double number() const {
    check(value_.is_number() ? value_.get<double>() : std::nan(""));
    return value_.get<double>();
  }

  long integer() const {
    // An integer field takes an integer token: 2.0 is refused, as a JSON reader would.
    check(value_.is_number_integer() ? static_cast<double>(value_.get<long long>()) : std::nan(""));
    return static_cast<long>(value_.get<long long>());
  }

 private:
  void check(double value) const {
    const std::string problem = toleranceValueProblem(key_, value);
    if (!problem.empty()) throw InputError(where_, key_, problem + ", got " + value_.dump());
  }

  const std::string& where_;
  const std::string& key_;
  const json& value_;
};

using Setter = std::function<void(Tolerance&, const FieldReader&)>;

// Every key but "preset"; optional limits take null as "not checked".
const std::map<std::string, Setter>& setters() {
  static const std::map<std::string, Setter> kAll = {
      {"fail",
       [](Tolerance& t, const FieldReader& r) {
         t.fail = r.isNull() ? std::nullopt : std::optional(r.number());
       }},
      {"failpercent", [](Tolerance& t, const FieldReader& r) { t.failpercent = r.number(); }},
      {"hardfail",
       [](Tolerance& t, const FieldReader& r) {
         t.hardfail = r.isNull() ? std::nullopt : std::optional(r.number());
       }},
      {"warn",
       [](Tolerance& t, const FieldReader& r) {
         t.warn = r.isNull() ? std::nullopt : std::optional(r.number());
       }},
      {"warnpercent", [](Tolerance& t, const FieldReader& r) { t.warnpercent = r.number(); }},
      {"max_bad_pixels",
       [](Tolerance& t, const FieldReader& r) {
         t.maxBadPixels = r.isNull() ? std::nullopt : std::optional(r.integer());
       }},
      {"bad_threshold", [](Tolerance& t, const FieldReader& r) { t.badThreshold = r.number(); }},
      {"position_radius",
       [](Tolerance& t, const FieldReader& r) {
         t.positionRadius =
             r.isNull() ? std::nullopt : std::optional(static_cast<int>(r.integer()));
       }},
      {"position_threshold",
       [](Tolerance& t, const FieldReader& r) { t.positionThreshold = r.number(); }},
      {"min_psnr_db",
       [](Tolerance& t, const FieldReader& r) {
         t.minPsnrDb = r.isNull() ? std::nullopt : std::optional(r.number());
       }},
      {"max_error",
       [](Tolerance& t, const FieldReader& r) {
         t.maxError = r.isNull() ? std::nullopt : std::optional(r.number());
       }},
      {"max_coverage_mismatch",
       [](Tolerance& t, const FieldReader& r) {
         t.maxCoverageMismatch = r.isNull() ? std::nullopt : std::optional(r.number());
       }},
      {"edge_tolerance_px",
       [](Tolerance& t, const FieldReader& r) {
         t.edgeTolerancePx = static_cast<int>(r.integer());
       }},
      {"max_flip_mean",
       [](Tolerance& t, const FieldReader& r) {
         t.maxFlipMean = r.isNull() ? std::nullopt : std::optional(r.number());
       }},
      {"max_flip_max",
       [](Tolerance& t, const FieldReader& r) {
         t.maxFlipMax = r.isNull() ? std::nullopt : std::optional(r.number());
       }},
  };
  return kAll;
}

std::string keyList() {
  std::string keys = "preset";
  for (const auto& [key, setter] : setters()) keys += ", " + key;
  return keys;
}

Tolerance presetNamed(const json& name, const std::string& where, const std::string& place) {
  if (!name.is_string())
    throw InputError(where, place,
                     "expected a preset name (" + knownPresets() + "), got " + name.dump());
  const std::string text = name.get<std::string>();
  for (const std::string& known : presetNames())
    if (text == known) return presetTolerance(text);
  throw InputError(where, place, "unknown preset '" + text + "' (expected " + knownPresets() + ")");
}

}  // namespace

const ToleranceRange& toleranceRange(const std::string& key) {
  constexpr double kBig = 1e300;
  static const std::map<std::string, ToleranceRange> kRanges = {
      {"fail", {0, kBig, ">= 0"}},
      {"failpercent", {0, 100, "in [0, 100]"}},
      {"hardfail", {0, kBig, ">= 0"}},
      {"warn", {0, kBig, ">= 0"}},
      {"warnpercent", {0, 100, "in [0, 100]"}},
      {"max_bad_pixels",
       {0, static_cast<double>(kMaxBadPixelsLimit), "in [0, 1099511627776]", true}},
      {"bad_threshold", {0, kBig, ">= 0"}},
      {"position_radius", {0, kMaxPositionRadius, "in [0, 16]", true}},
      {"position_threshold", {0, kBig, ">= 0"}},
      {"min_psnr_db", {0, kBig, ">= 0 (dB)"}},
      {"max_error", {0, kBig, ">= 0"}},
      {"max_coverage_mismatch", {0, 1, "in [0, 1]"}},
      {"edge_tolerance_px", {0, 64, "in [0, 64]", true}},
      {"max_flip_mean", {0, 1, "in [0, 1]"}},
      {"max_flip_max", {0, 1, "in [0, 1]"}},
  };
  return kRanges.at(key);
}

std::string toleranceValueProblem(const std::string& key, double value) {
  const ToleranceRange& r = toleranceRange(key);
  // NaN fails every comparison: without isfinite it would switch the check off unnoticed.
  const bool ok = std::isfinite(value) && value >= r.lo && value <= r.hi &&
                  (!r.integer || value == std::floor(value));
  if (ok) return {};
  return std::string(r.integer ? "expected an integer " : "expected a finite number ") + r.text;
}

Tolerance Tolerance::checkDefault() {
  Tolerance t;
  t.minPsnrDb = 50.0;
  t.maxCoverageMismatch = 0.001;
  return t;
}

json Tolerance::toJson() const {
  json j{{"preset", preset.empty() ? json() : json(preset)},
         {"fail", optionalJson(fail)},
         {"failpercent", failpercent},
         {"hardfail", optionalJson(hardfail)},
         {"warn", optionalJson(warn)},
         {"warnpercent", warnpercent},
         {"max_bad_pixels", optionalJson(maxBadPixels)},
         {"bad_threshold", badThreshold},
         {"position_radius", optionalJson(positionRadius)},
         {"position_threshold", positionThreshold},
         {"min_psnr_db", optionalJson(minPsnrDb)},
         {"max_error", optionalJson(maxError)},
         {"max_coverage_mismatch", optionalJson(maxCoverageMismatch)},
         {"edge_tolerance_px", edgeTolerancePx}};
  if (maxFlipMean) j["max_flip_mean"] = *maxFlipMean;
  if (maxFlipMax) j["max_flip_max"] = *maxFlipMax;
  return j;
}

Tolerance Tolerance::fromJson(const json& j, const std::string& where) {
  if (j.is_string()) return presetNamed(j, where, "");
  if (!j.is_object())
    throw InputError(where, "",
                     "expected a preset name or an object of tolerance fields, got " + j.dump());
  Tolerance t;
  if (const auto p = j.find("preset"); p != j.end() && !p->is_null())
    t = presetNamed(*p, where, "preset");
  for (const auto& [key, value] : j.items()) {
    if (key == "preset") continue;
    const auto setter = setters().find(key);
    if (setter == setters().end())
      throw InputError(where, key, "unknown key (expected " + keyList() + ")");
    setter->second(t, FieldReader(where, key, value));
  }
  return t;
}

const std::vector<std::string>& presetNames() {
  static const std::vector<std::string> kNames = {"exact", "piglit", "blender", "deqp"};
  return kNames;
}

Tolerance presetTolerance(const std::string& name) {
  Tolerance t;
  t.preset = name;
  if (name == "exact") {
    // Every pixel equal, colour and coverage.
    t.hardfail = 0.0;
    t.maxCoverageMismatch = 0.0;
  } else if (name == "piglit") {
    // piglit_set_tolerance_for_bits: 3 / 2^bits per channel for 8 bits, failing at
    // |a - b| >= 3/256; with 8-bit data (steps of 1/255) "> 3/256" fails the same pixels.
    t.fail = 3.0 / 256.0;
    t.failpercent = 0.0;
    t.hardfail = 3.0 / 256.0;
  } else if (name == "blender") {
    // Blender's render tests (its render_report module): idiff/oiiotool --fail 0.016
    // --failpercent 1.
    t.fail = 0.016;
    t.failpercent = 1.0;
  } else if (name == "deqp") {
    // dEQP's position-deviation compare with a one-pixel deviation; 0.05 is the top of the
    // range tcuImageCompare recommends for its fuzzy thresholds.
    t.positionRadius = 1;
    t.positionThreshold = 0.05;
  } else {
    throw InputError("unknown tolerance preset '" + name + "' (expected " + knownPresets() + ")");
  }
  return t;
}

}  // namespace phongdiff::report
