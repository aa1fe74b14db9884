#include "CliRun.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace phongdiff::test {

namespace fs = std::filesystem;

int CliResult::errLines() const {
  return static_cast<int>(std::count(err.begin(), err.end(), '\n'));
}

static std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

CliResult runPhongdiff(const std::string& args) {
  TempDir capture;
  const fs::path out = capture / "stdout", err = capture / "stderr";
  const std::string cmd = std::string("'") + PHONGDIFF_EXE + "' " + args + " >'" + out.string() +
                          "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace phongdiff::test
