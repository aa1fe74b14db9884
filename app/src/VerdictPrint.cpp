#include "VerdictPrint.hpp"

#include <cstdio>

#include "phongdiff/compare/ComparisonSummary.hpp"

namespace phongdiff::app {

void printSummary(const compare::Comparison& c) {
  for (const std::string& line : compare::summaryLines(c)) std::printf("  %s\n", line.c_str());
}

int printVerdict(const report::Verdict& v) {
  for (const std::string& line : v.summaryLines()) std::printf("%s\n", line.c_str());
  return v.exitCode();
}

}  // namespace phongdiff::app
