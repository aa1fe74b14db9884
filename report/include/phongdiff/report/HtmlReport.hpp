#pragma once
// The HTML report of check, compare --out and regress (docs/report.md): one
// self-contained file, failures first, per case the pictures (A, B, heatmaps, an A/B
// slider and a click-to-flip), the metrics, the verdict's checks and the command that
// updates the golden. No network reference: scripts and styles are inline, images are
// PNGs beside the report or embedded as data URIs.
#include <string>
#include <vector>

#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/core/Image.hpp"
#include "phongdiff/report/CaseResult.hpp"

namespace phongdiff::report {

struct HtmlOptions {
  // false: <img src> names the PNG relative to the report (the report must stay beside
  // its images); true: each PNG is read and embedded as a base64 data URI, so the one
  // file can be mailed or attached to a CI run on its own.
  bool embedImages = false;
  // Where the cases' relative image paths are read from (embedding, and telling a
  // missing image); "" means the directory of the report's path.
  std::string imageDir;
};

// The page as text. Images are looked up in options.image_dir ("" = the current
// directory); an image that is not there is shown as "missing", never as a broken link.
std::string htmlReport(const std::string& title, const std::vector<CaseResult>& cases,
                       const HtmlOptions& options = {});

// Writes htmlReport(...) to `path` atomically (core::writeTextFileAtomic). Write the
// images first: they are looked up (and embedded) as the report is made.
void writeHtmlReport(const std::string& path, const std::string& title,
                     const std::vector<CaseResult>& cases, const HtmlOptions& options = {});

// The images of one case, relative to the report's directory ("" when absent); flip is the
// ꟻLIP map, shown beside the heatmap.
struct CaseImages {
  std::string a, b, heatmap, signedHeatmap;
  std::string labelA = "A", labelB = "B";
  std::string flip = "";
};

// A case that ran: its metrics, verdict and tolerance.
CaseResult caseResultFrom(const std::string& name, const compare::Metrics& metrics,
                          const Verdict& verdict, const Tolerance& tolerance,
                          const CaseImages& images);

// check --out and compare --out: one comparison judged against `tolerance` (judge()),
// as the one case of their report.html. `seconds` is the case's wall time.
CaseResult comparisonCase(const std::string& name, const compare::Comparison& comparison,
                          const core::Image& a, const core::Image& b, const Tolerance& tolerance,
                          const CaseImages& images, double seconds = 0.0);

}  // namespace phongdiff::report
