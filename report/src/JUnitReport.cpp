#include "phongdiff/report/JUnitReport.hpp"

#include <cstdio>

#include "HtmlText.hpp"
#include "phongdiff/core/AtomicFile.hpp"
#include "phongdiff/core/TextFormat.hpp"

namespace phongdiff::report {

std::string xmlEscape(const std::string& text) {
  // The five entities are HTML's (&#39; is XML too); XML 1.0 cannot hold the other
  // control characters even as character references, so they become '?'.
  std::string clean = text;
  for (char& ch : clean) {
    const auto c = static_cast<unsigned char>(ch);
    if ((c < 0x20 && ch != '\t' && ch != '\n' && ch != '\r') || c == 0x7f) ch = '?';
  }
  return htmlEscape(clean);
}

std::string figuresText(const compare::Metrics& m) {
  if (m.identical) return "identical images";
  const compare::Figures& f = m.all;
  std::string s;
  if (f.psnrDb) s += core::formatText("PSNR %.2f dB, ", *f.psnrDb);
  s += core::formatText("max error %.3g", f.maxAbsError);
  if (f.maxAbsErrorChannel >= 0)
    s += core::formatText(" at (%d, %d)", f.maxAbsErrorX, f.maxAbsErrorY);
  return s + ", coverage mismatch " + std::to_string(f.coverageMismatch) + " px";
}

std::string failureMessage(const CaseResult& r) {
  std::string msg;
  if (!r.error.empty()) msg = r.error;
  const std::string figures = r.metrics ? figuresText(*r.metrics) : std::string();
  if (!figures.empty()) msg += (msg.empty() ? "" : "; ") + figures;
  if (r.error.empty())
    for (const std::string& line : r.verdict.summaryLines()) {
      std::string t = line;
      t.erase(0, t.find_first_not_of(' '));
      if (!t.empty()) msg += (msg.empty() ? "" : "; ") + t;
    }
  if (!r.updateCommand.empty()) msg += "; to accept this image as the golden: " + r.updateCommand;
  return msg;
}

std::string junitXml(const std::string& suiteName, const std::vector<CaseResult>& cases) {
  int failures = 0;
  double seconds = 0.0;
  for (const CaseResult& r : cases) {
    failures += r.failed() ? 1 : 0;
    seconds += r.seconds;
  }
  char time[32];
  const auto fmt = [&time](double s) {
    std::snprintf(time, sizeof time, "%.3f", s);
    return std::string(time);
  };
  const std::string suite = xmlEscape(suiteName);
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<testsuites name=\"" + suite + "\" tests=\"" + std::to_string(cases.size()) +
       "\" failures=\"" + std::to_string(failures) + "\" errors=\"0\"" + " time=\"" + fmt(seconds) +
       "\">\n";
  x += "  <testsuite name=\"" + suite + "\" tests=\"" + std::to_string(cases.size()) +
       "\" failures=\"" + std::to_string(failures) + "\" errors=\"0\"" + " skipped=\"0\" time=\"" +
       fmt(seconds) + "\">\n";
  for (const CaseResult& r : cases) {
    x += "    <testcase classname=\"" + suite + "\" name=\"" + xmlEscape(r.name) + "\" time=\"" +
         fmt(r.seconds) + "\"";
    if (!r.failed()) {
      x += "/>\n";
      continue;
    }
    // A case that could not run (no golden, a failing command) is a failure of the
    // case, as CI shows it; <error> would read as a fault of the test harness.
    const std::string msg = xmlEscape(failureMessage(r));
    x += ">\n      <failure message=\"" + msg + "\" type=\"" +
         (r.error.empty() ? "tolerance" : "case") + "\">" + msg + "</failure>\n";
    x += "    </testcase>\n";
  }
  x += "  </testsuite>\n</testsuites>\n";
  return x;
}

void writeJUnit(const std::string& path, const std::string& suiteName,
                const std::vector<CaseResult>& cases) {
  core::writeTextFileAtomic(path, junitXml(suiteName, cases));
}

}  // namespace phongdiff::report
