#pragma once
// One case of a regress run: the CaseResult every report is written from, and what
// only results.json records (the case, its golden, what happened to it).
#include <string>

#include "phongdiff/report/CaseResult.hpp"
#include "phongdiff/report/SuiteCase.hpp"

namespace phongdiff::report {

struct RegressRecord {
  SuiteCase suiteCase;
  CaseResult result;
  std::string goldenUpdate;       // "" (untouched), "written" (was missing) or "rewritten" (failed)
  bool goldenStale = false;       // the golden was made from another version of the scene file
  std::string description;        // what made the tested image (renderer description or command)
  std::string goldenDescription;  // what made the golden, from its metadata ("" if unknown)
  std::string command;            // the outside command as run (substituted), or ""
};

}  // namespace phongdiff::report
