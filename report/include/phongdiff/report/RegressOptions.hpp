#pragma once
// What `phongdiff regress` was asked to do (docs/regress.md).
#include <functional>
#include <optional>
#include <string>

#include "phongdiff/compare/FlipOptions.hpp"
#include "phongdiff/report/Goldens.hpp"
#include "phongdiff/report/Shard.hpp"

namespace phongdiff::report {

struct RegressOptions {
  std::string suite;  // the suite file
  std::string out;    // the output directory, replaced as a whole
  GoldenUpdate update = GoldenUpdate::None;
  std::optional<Shard> shard;
  std::string caseName;  // run only this case ("" for all)
  std::string version;   // phongdiff's version, recorded with new goldens

  // The front end's words, so that this library names none of its options:
  // the command that accepts a case's image as its golden (by the case's name; none when
  // empty), and what to do about a missing golden ("run with --update-missing").
  std::function<std::string(const std::string& caseName)> updateCommand;
  std::string missingGoldenAdvice;
  // The phongdiff executable (an absolute path) that command cases are given as
  // PHONGDIFF in their environment and as {phongdiff} in their template; "" for none.
  std::string executable;
  // ꟻLIP for every case (--flip); a case whose tolerance has a ꟻLIP limit computes it anyway,
  // with these options or the defaults. The golden is ꟻLIP's reference.
  std::optional<compare::FlipOptions> flip;
};

}  // namespace phongdiff::report
