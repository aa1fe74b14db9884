#include "CliRun.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace phongdiff::test {

namespace fs = std::filesystem;

int CliResult::errLines() const {
  return static_cast<int>(std::count(err.begin(), err.end(), '\n'));
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

CliResult runPhongdiff(const std::string& args, const std::string& env) {
  TempDir capture;
  const fs::path out = capture / "stdout", err = capture / "stderr";
  const std::string cmd = (env.empty() ? std::string() : "env " + env + " ") + "'" + PHONGDIFF_EXE +
                          "' " + args + " >'" + out.string() + "' 2>'" + err.string() +
                          "' </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

RunningPhongdiff::RunningPhongdiff(const std::string& env, const std::string& args) {
  // exec: the shell becomes phongdiff, so pid_ is phongdiff's own.
  const std::string cmd = "exec env " + env + " '" + PHONGDIFF_EXE + "' " + args + " >'" +
                          (capture_ / "stdout").string() + "' 2>'" +
                          (capture_ / "stderr").string() + "' </dev/null";
  pid_ = ::fork();
  if (pid_ == 0) {
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
}

RunningPhongdiff::~RunningPhongdiff() {
  if (pid_ > 0 && status_ < 0) {
    ::kill(pid_, SIGKILL);
    wait();
  }
}

namespace {
int exitCodeOf(int status) {
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}
}  // namespace

bool RunningPhongdiff::waitForFile(const std::string& path, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (fs::exists(path)) return true;
    int status = 0;
    if (status_ < 0 && ::waitpid(pid_, &status, WNOHANG) == pid_) {
      status_ = exitCodeOf(status);  // it ended first
      return fs::exists(path);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

void RunningPhongdiff::signal(int sig) const {
  ::kill(pid_, sig);
}

int RunningPhongdiff::wait() {
  if (status_ >= 0) return status_;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  status_ = exitCodeOf(status);
  return status_;
}

std::string RunningPhongdiff::err() const {
  return slurp(capture_ / "stderr");
}

}  // namespace phongdiff::test
