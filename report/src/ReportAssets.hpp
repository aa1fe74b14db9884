#pragma once
// The HTML report's style sheet and script (report/assets/), embedded at build time by
// cmake/EmbedText.cmake: the report stays one self-contained file.
namespace phongdiff::report::assets {

extern const char* const kReportCss;
extern const char* const kReportJs;

}  // namespace phongdiff::report::assets
