#pragma once
// compare --out DIR's report.html (docs/report.md): one case over the picture set that
// compare::writeComparisonPictures puts in DIR (a.png, b.png, heatmap.png, signed.png).
#include <string>
#include <vector>

#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/core/OutputDirectory.hpp"
#include "phongdiff/report/Tolerance.hpp"
#include "phongdiff/report/Verdict.hpp"

namespace phongdiff::report {

// The name to add to the OutputDirectory's own names.
constexpr const char* kReportName = "report.html";

// Writes out.file(kReportName). Call it after the pictures and before out.commit():
// the pictures are looked up as it writes, and one that is absent shows as "missing".
void writeCompareReport(const core::OutputDirectory& out, const std::string& title,
                        const std::string& caseName, const compare::Comparison& comparison,
                        const Verdict& verdict, const Tolerance& tolerance,
                        const std::string& labelA, const std::string& labelB,
                        const std::vector<std::string>& provenance = {});

}  // namespace phongdiff::report
