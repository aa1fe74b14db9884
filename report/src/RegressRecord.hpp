#pragma once
// One case of a regress run: the CaseResult every report is written from, and what
// only results.json records (the case, its golden, what happened to it).
#include <string>

#include "phongdiff/compare/PixelEncoding.hpp"
#include "phongdiff/report/CaseResult.hpp"
#include "phongdiff/report/Provenance.hpp"
#include "phongdiff/report/SuiteCase.hpp"

namespace phongdiff::report {

struct RegressRecord {
  SuiteCase suiteCase;
  CaseResult result;
  std::string goldenUpdate;       // "" (untouched), "written" (was missing) or "rewritten" (failed)
  bool goldenStale = false;       // the golden was made from another version of the scene file
  std::string description;        // what made the tested image (renderer description or command)
  std::string goldenDescription;  // what made the golden, from its metadata ("" if unknown)
  ProvenanceKeys provenance;      // the tested image's renderer's (GL: platform, device)
  ProvenanceKeys goldenProvenance;  // the golden's, from its metadata
  std::string command;              // the outside command as run (substituted), or ""
  // How the tested image's values are encoded: linear for a render, the {out} file's for a
  // command (an sRGB PNG, a linear EXR), for ꟻLIP.
  compare::PixelEncoding testedEncoding = compare::PixelEncoding::Linear;
};

}  // namespace phongdiff::report
