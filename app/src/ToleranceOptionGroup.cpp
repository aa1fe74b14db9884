#include "ToleranceOptionGroup.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <system_error>

#include "OptionParsing.hpp"

namespace phongdiff::app {

namespace {

// The word as a number, NaN when it is none: an integer field takes only an integer, as a
// suite file's field takes only an integer token.
double numberIn(const std::string& text, bool integer) {
  const char* begin = text.c_str();
  const char* end = begin + text.size();
  if (integer) {
    long long n = 0;
    const auto [next, ec] = std::from_chars(begin, end, n);
    return text.empty() || ec != std::errc() || next != end ? std::nan("") : static_cast<double>(n);
  }
  char* next = nullptr;
  const double x = std::strtod(begin, &next);
  return text.empty() || next != end ? std::nan("") : x;
}

// The option of the tolerance field `key` accepts what report::Tolerance accepts there;
// CLI11 prefixes the library's message with the option's name. --help shows an integer
// field's range as CLI::Range does.
CLI::Validator fieldValidator(const std::string& key) {
  const report::ToleranceRange& range = report::toleranceRange(key);
  const std::string description =
      range.integer ? "INT in [" + std::to_string(static_cast<long long>(range.lo)) + " - " +
                          std::to_string(static_cast<long long>(range.hi)) + "]"
                    : "NUMBER";
  return CLI::Validator(
      [key, integer = range.integer](std::string& text) -> std::string {
        const std::string problem = report::toleranceValueProblem(key, numberIn(text, integer));
        return problem.empty() ? problem : problem + ", got '" + shortText(text) + "'";
      },
      description);
}

CLI::Validator presetValidator() {
  return CLI::Validator(
      [](std::string& text) {
        const auto& names = report::presetNames();
        if (std::find(names.begin(), names.end(), text) != names.end()) return std::string();
        return "expected " + wordList(names) + ", got '" + shortText(text) + "'";
      },
      "PRESET");
}

}  // namespace

void ToleranceOptionGroup::addTo(CLI::App& cmd) {
  cmd.add_option("--tolerance", preset_,
                 "a preset of limits: exact | piglit | blender | deqp (docs/verdicts.md); the "
                 "options below override its fields")
      ->check(presetValidator());
  const auto field = [&cmd](const char* name, auto& value, const char* key, const char* what) {
    cmd.add_option(name, value, what)->check(fieldValidator(key));
  };
  field("--fail", fail_, "fail",
        "fail (exit 1) when more than --failpercent % of pixels are above this error");
  field("--failpercent", failpercent_, "failpercent",
        "the share of pixels allowed above --fail (default 0)");
  field("--hardfail", hardfail_, "hardfail", "fail (exit 1) when any pixel's error is above this");
  field("--warn", warn_, "warn",
        "WARN (exit 0) when more than --warnpercent % of pixels are above this error");
  field("--warnpercent", warnpercent_, "warnpercent",
        "the share of pixels allowed above --warn (default 0)");
  field("--max-bad-pixels", maxBadPixels_, "max_bad_pixels",
        "fail (exit 1) when more pixels than this have an error above --bad-threshold");
  field("--bad-threshold", badThreshold_, "bad_threshold",
        "the error above which a pixel is bad (default 0)");
  field("--position-radius", positionRadius_, "position_radius",
        "fail (exit 1) when a pixel has no match within this many pixels in the other image "
        "(dEQP)");
  field("--position-threshold", positionThreshold_, "position_threshold",
        "the largest channel difference of a match (default 0)");
  field("--min-psnr", minPsnrDb_, "min_psnr_db", "fail (exit 1) below this PSNR in dB");
  field("--max-error", maxError_, "max_error", "fail (exit 1) above this max abs error");
  field("--max-coverage-mismatch", maxCoverageMismatch_, "max_coverage_mismatch",
        "fail (exit 1) above this fraction of covered pixels with differing coverage");
  field("--edge-tolerance", edgeTolerancePx_, "edge_tolerance_px",
        "exclude pixels within PX of a coverage edge from the thresholds");
  field("--max-flip-mean", maxFlipMean_, "max_flip_mean",
        "fail (exit 1) above this mean FLIP error (computes FLIP)");
  field("--max-flip-max", maxFlipMax_, "max_flip_max",
        "fail (exit 1) above this largest FLIP error (computes FLIP)");
}

report::Tolerance ToleranceOptionGroup::tolerance(const report::Tolerance& fallback) const {
  report::Tolerance t = preset_.empty() ? fallback : report::presetTolerance(preset_);
  if (fail_) t.fail = fail_;
  if (failpercent_) t.failpercent = *failpercent_;
  if (hardfail_) t.hardfail = hardfail_;
  if (warn_) t.warn = warn_;
  if (warnpercent_) t.warnpercent = *warnpercent_;
  if (maxBadPixels_) t.maxBadPixels = maxBadPixels_;
  if (badThreshold_) t.badThreshold = *badThreshold_;
  if (positionRadius_) t.positionRadius = positionRadius_;
  if (positionThreshold_) t.positionThreshold = *positionThreshold_;
  if (minPsnrDb_) t.minPsnrDb = minPsnrDb_;
  if (maxError_) t.maxError = maxError_;
  if (maxCoverageMismatch_) t.maxCoverageMismatch = maxCoverageMismatch_;
  if (edgeTolerancePx_) t.edgeTolerancePx = *edgeTolerancePx_;
  if (maxFlipMean_) t.maxFlipMean = maxFlipMean_;
  if (maxFlipMax_) t.maxFlipMax = maxFlipMax_;
  return t;
}

}  // namespace phongdiff::app
