#pragma once
// Runs the phongdiff executable as a user would and captures what it says.
#include <string>

#include "support/TempDir.hpp"

namespace phongdiff::test {

struct CliResult {
  int exitCode = -1;
  std::string out;  // stdout
  std::string err;  // stderr
  int errLines() const;
};

CliResult runPhongdiff(const std::string& args);

}  // namespace phongdiff::test
