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

// `env`: extra environment, "NAME=value ...".
// The whole content of a file (empty when it cannot be read).
std::string slurp(const std::filesystem::path& p);

CliResult runPhongdiff(const std::string& args, const std::string& env = "");

// phongdiff started in the background with extra environment ("NAME=value ..."), for
// the tests that interrupt it. wait() returns the exit code, or 128 + the signal.
class RunningPhongdiff {
 public:
  RunningPhongdiff(const std::string& env, const std::string& args);
  ~RunningPhongdiff();
  RunningPhongdiff(const RunningPhongdiff&) = delete;
  RunningPhongdiff& operator=(const RunningPhongdiff&) = delete;

  // Waits (at most `seconds`) until the file `path` exists; false on time-out or exit.
  bool waitForFile(const std::string& path, double seconds);
  void signal(int sig) const;
  int wait();
  std::string err() const;

 private:
  TempDir capture_;
  int pid_ = -1;
  int status_ = -1;
};

}  // namespace phongdiff::test
