#include "phongdiff/report/CompareReport.hpp"

#include "phongdiff/report/HtmlReport.hpp"

namespace phongdiff::report {

void writeCompareReport(const core::OutputDirectory& out, const std::string& title,
                        const std::string& caseName, const compare::Comparison& comparison,
                        const Verdict& verdict, const Tolerance& tolerance,
                        const std::string& labelA, const std::string& labelB,
                        const std::vector<std::string>& provenance) {
  // The names of the set compare::writeComparisonPictures writes.
  const CaseImages images{"a.png",
                          "b.png",
                          "heatmap.png",
                          "signed.png",
                          labelA,
                          labelB,
                          comparison.flip ? "flip.png" : ""};
  CaseResult c = caseResultFrom(caseName, comparison.metrics, verdict, tolerance, images);
  c.provenance = provenance;
  out.write(kReportName, [&](const std::string& path) { writeHtmlReport(path, title, {c}); });
}

}  // namespace phongdiff::report
