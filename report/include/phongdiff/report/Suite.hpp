#pragma once
// A regression suite file (docs/regress.md): a name, a goldens directory and cases.
// Every fault is a core::InputError "SUITE: /json/pointer: what was expected".
#include <string>
#include <vector>

#include "phongdiff/report/SuiteCase.hpp"

namespace phongdiff::report {

struct Suite {
  std::string name;
  std::string file;     // the suite file as given
  std::string goldens;  // the goldens directory (resolved against the suite file's directory)
  std::vector<SuiteCase> cases;

  // Reads and validates `path`: unknown keys, wrong types, duplicate case names, a
  // missing scene file, an unknown preset or option word are all InputErrors.
  static Suite load(const std::string& path);
  // The same from a parsed document; `dir` resolves relative paths.
  static Suite fromJson(const nlohmann::json& doc, const std::string& file, const std::string& dir);
};

}  // namespace phongdiff::report
