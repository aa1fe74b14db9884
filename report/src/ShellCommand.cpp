#include "phongdiff/report/ShellCommand.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

extern char** environ;

namespace phongdiff::report {

std::string shellQuote(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string substitutePlaceholders(const std::string& command,
                                   const std::map<std::string, std::string>& values) {
  std::string out;
  for (std::size_t i = 0; i < command.size();) {
    bool replaced = false;
    if (command[i] == '{') {
      for (const auto& [key, value] : values) {
        const std::string token = "{" + key + "}";
        if (command.compare(i, token.size(), token) == 0) {
          out += shellQuote(value);
          i += token.size();
          replaced = true;
          break;
        }
      }
    }
    if (!replaced) out += command[i++];
  }
  return out;
}

std::string CommandOutcome::describe() const {
  std::string s;
  if (timedOut)
    s = "timed out and was killed";
  else if (signal != 0)
    s = std::string("was killed by signal ") + std::to_string(signal) + " (" + strsignal(signal) +
        ")";
  else
    s = "exited with status " + std::to_string(exitStatus);
  if (!stderrLastLine.empty()) s += ": " + stderrLastLine;
  return s;
}

namespace {

std::string lastLine(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line, last;
  while (std::getline(in, line)) {
    for (char& c : line)
      if (static_cast<unsigned char>(c) < 0x20) c = ' ';
    while (!line.empty() && line.back() == ' ') line.pop_back();
    if (!line.empty()) last = line;
  }
  if (last.size() > 200) last = last.substr(0, 200) + "...";
  return last;
}

// This process's environment with `set` replacing or adding variables; the strings live
// as long as the object.
class Environment {
 public:
  explicit Environment(const std::map<std::string, std::string>& set) {
    for (char** e = environ; *e; ++e) {
      const std::string entry = *e;
      if (!set.contains(entry.substr(0, entry.find('=')))) entries_.push_back(entry);
    }
    for (const auto& [name, value] : set) entries_.push_back(name + "=" + value);
    for (std::string& entry : entries_) pointers_.push_back(entry.data());
    pointers_.push_back(nullptr);
  }
  char** get() { return pointers_.data(); }

 private:
  std::vector<std::string> entries_;
  std::vector<char*> pointers_;
};

// Removes the file when it goes out of scope.
struct TempFile {
  std::string path;
  ~TempFile() {
    if (!path.empty()) ::unlink(path.c_str());
  }
};

}  // namespace

CommandOutcome runShellCommand(const std::string& command, const std::string& workDir,
                               double timeoutSeconds,
                               const std::map<std::string, std::string>& environment) {
  TempFile err;
  {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "phongdiff-cmd-XXXXXX").string();
    const int fd = ::mkstemp(pattern.data());
    if (fd < 0)
      throw std::runtime_error("cannot create a temporary file: " + std::string(strerror(errno)));
    ::close(fd);
    err.path = pattern;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, err.path.c_str(), O_WRONLY | O_TRUNC, 0);
  if (!workDir.empty()) posix_spawn_file_actions_addchdir_np(&actions, workDir.c_str());
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // Its own process group, so that a time-out kills the shell's children too.
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);

  const char* argv[] = {"sh", "-c", command.c_str(), nullptr};
  Environment env(environment);
  pid_t pid = -1;
  const int rc =
      ::posix_spawn(&pid, "/bin/sh", &actions, &attr, const_cast<char**>(argv), env.get());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) throw std::runtime_error("cannot start /bin/sh: " + std::string(strerror(rc)));

  CommandOutcome outcome;
  const auto until =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
  int status = 0;
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR)
      throw std::runtime_error("waitpid: " + std::string(strerror(errno)));
    if (std::chrono::steady_clock::now() >= until) {
      ::kill(-pid, SIGKILL);
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      outcome.timedOut = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (WIFEXITED(status)) outcome.exitStatus = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) outcome.signal = outcome.timedOut ? SIGKILL : WTERMSIG(status);
  if (outcome.timedOut) outcome.signal = 0;
  outcome.stderrLastLine = lastLine(err.path);
  return outcome;
}

}  // namespace phongdiff::report
