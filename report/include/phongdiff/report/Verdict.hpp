#pragma once
// The verdict of one comparison against a Tolerance: pass, warn or fail, each check
// with its value, limit and margin, and the tightest tolerance that would still pass.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/core/Image.hpp"
#include "phongdiff/report/Tolerance.hpp"

namespace phongdiff::report {

enum class Outcome { Pass, Warn, Fail };
const char* outcomeName(Outcome o);  // "PASS", "WARN", "FAIL"

struct Check {
  std::string name;    // e.g. "failpercent", "hardfail", "min_psnr_db", "max_bad_pixels"
  double value = 0.0;  // what the comparison measured
  double limit = 0.0;  // what the tolerance allows
  bool pass = true;
  bool warnOnly = false;  // a warn check: failing it gives WARN, not FAIL
  std::string text;       // one short sentence, e.g. "2.31% of pixels above 0.004 > 1%"
  bool atLeast = false;   // passes when value >= limit (PSNR); otherwise when value <= limit
  // Room left before the limit: limit - value (value - limit when atLeast); < 0 when failed.
  double margin() const { return atLeast ? value - limit : limit - value; }
};

struct Verdict {
  Outcome outcome = Outcome::Pass;
  std::string preset;         // Tolerance::preset, "" for a hand-made tolerance
  std::vector<Check> checks;  // every check the tolerance asked for, in a fixed order
  // The tightest limits that would still pass (same keys as Tolerance::toJson()).
  nlohmann::json tightest;
  int exitCode() const { return outcome == Outcome::Fail ? 1 : 0; }
  // "  PASS (piglit): ..." then one line per failed check and "could be tightened to".
  std::vector<std::string> summaryLines() const;
  // {outcome, preset, checks [{name, value, limit, margin, pass, warn_only, text}], tightest};
  // a non-finite value or margin (the PSNR of equal colours) is null.
  nlohmann::json toJson() const;
};

// `a` and `b` are the compared images (the position deviation looks at neighbours); `c`
// must be compare(a, b) with t.edge_tolerance_px when that is > 0 (std::invalid_argument).
Verdict judge(const compare::Comparison& c, const core::Image& a, const core::Image& b,
              const Tolerance& t);

// Whether judge(c, a, b, t) reads the images' pixels (for the edge tolerance's mask and the
// position check) and not only their sizes: when it does not, a and b may be images of the
// compared size with no pixels (a comparison made from ByteImages).
bool judgeReadsPixels(const Tolerance& t);

}  // namespace phongdiff::report
