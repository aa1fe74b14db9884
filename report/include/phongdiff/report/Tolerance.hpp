#pragma once
// What a comparison must meet to pass (docs/verdicts.md): idiff-style thresholds, a
// pixel-count limit, a dEQP-style position deviation, PSNR / max-error / coverage
// bounds, or a named preset of them. Every limit is optional: an unset one is not checked.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace phongdiff::report {

// The largest position_radius and max_bad_pixels accepted: the position check costs
// (2r + 1)^2 per pixel; no image has 2^40 pixels.
inline constexpr int kMaxPositionRadius = 16;
inline constexpr long kMaxBadPixelsLimit = 1L << 40;

struct Tolerance {
  std::string preset;  // the preset it came from ("exact", "piglit", ...), or "" hand-made

  // idiff: fail when more than failpercent % of pixels have an error above `fail`, or
  // any pixel an error above `hardfail`; warn (exit 0, WARN) likewise with `warn`.
  // A pixel's error is the max over R, G, B of |a - b| (ErrorMap::error).
  std::optional<double> fail;
  double failpercent = 0.0;
  std::optional<double> hardfail;
  std::optional<double> warn;
  double warnpercent = 0.0;

  // WPT / Firefox fuzzy: at most max_bad_pixels pixels with an error above bad_threshold.
  std::optional<long> maxBadPixels;
  double badThreshold = 0.0;

  // dEQP: a pixel passes when some pixel within position_radius px (Chebyshev) in the
  // other image is within position_threshold of it, checked both ways.
  std::optional<int> positionRadius;
  double positionThreshold = 0.0;

  std::optional<double> minPsnrDb;
  std::optional<double> maxError;
  std::optional<double> maxCoverageMismatch;  // a fraction of the covered pixels
  int edgeTolerancePx = 0;  // figures taken over the edge-tolerant pixels when > 0

  // ꟻLIP (compare::FlipFigures): its mean and its largest value; a comparison judged with
  // either must have computed ꟻLIP (needsFlip()).
  std::optional<double> maxFlipMean;
  std::optional<double> maxFlipMax;
  bool needsFlip() const { return maxFlipMean.has_value() || maxFlipMax.has_value(); }

  // Every field by its JSON name (the suite file's "tolerance" object); unset -> null, but
  // max_flip_mean and max_flip_max only when set (a tolerance without them keeps its bytes).
  nlohmann::json toJson() const;
  // A preset name (string) or an object of the fields above, optionally with "preset"
  // as its base. Throws core::InputError(where, ...) on an unknown name or key, a
  // non-finite or negative number.
  static Tolerance fromJson(const nlohmann::json& j, const std::string& where);

  // What `phongdiff check` demands without a --tolerance preset (docs/verdicts.md): PSNR of
  // at least 50 dB and at most 0.1 % of the covered pixels with differing coverage.
  static Tolerance checkDefault();
};

// The values one field accepts, by its JSON name ("fail", "failpercent", ...): checked the
// same way in a suite file and on the command line (whose options take the same names with
// dashes). Integer fields accept the integers in [lo, hi]. Throws std::out_of_range for a
// name that is not a field.
struct ToleranceRange {
  double lo, hi;
  const char* text;  // how a message states it: ">= 0", "in [0, 100]"
  bool integer = false;
};
const ToleranceRange& toleranceRange(const std::string& key);

// The one rule of a field's value, for a suite file's number and a command-line word alike:
// "" when `value` is acceptable for the field `key`, else what was expected ("expected a
// finite number >= 0", "expected an integer in [0, 16]"). NaN stands for a value that is
// no number at all. The caller adds where it was and what it got, as its input wrote it.
std::string toleranceValueProblem(const std::string& key, double value);

// "exact", "piglit", "blender", "deqp" (docs/verdicts.md gives each one's origin).
const std::vector<std::string>& presetNames();
// Throws core::InputError naming the known presets when `name` is not one.
Tolerance presetTolerance(const std::string& name);

}  // namespace phongdiff::report
