#pragma once
// The JUnit XML of a run (docs/regress.md), as CI systems (GitLab, Jenkins, GitHub
// test reporters) read it: one <testsuite>, one <testcase> per case, <failure> with the
// figures and the verdict, <error> for a case that could not run.
#include <string>
#include <vector>

#include "phongdiff/report/CaseResult.hpp"

namespace phongdiff::report {

// `text` with &, <, >, " and ' escaped, and every control character XML 1.0 cannot
// hold (all below 0x20 but tab, LF, CR) replaced by '?'.
std::string xmlEscape(const std::string& text);

// "PSNR 41.20 dB, max error 0.0392 at (10, 4), coverage mismatch 3 px", or "identical images".
std::string figuresText(const compare::Metrics& metrics);

// The failure message of a case: figures, the verdict's lines, the update command.
std::string failureMessage(const CaseResult& r);

std::string junitXml(const std::string& suiteName, const std::vector<CaseResult>& cases);
// Written atomically (core::writeTextFileAtomic).
void writeJUnit(const std::string& path, const std::string& suiteName,
                const std::vector<CaseResult>& cases);

}  // namespace phongdiff::report
