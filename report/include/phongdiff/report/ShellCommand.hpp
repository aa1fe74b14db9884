#pragma once
// An outside renderer's command line (docs/regress.md): {name} placeholders replaced by
// shell-quoted values, run by /bin/sh -c with a time limit.
#include <map>
#include <string>

namespace phongdiff::report {

// 'text' for the shell: single quotes, an inner ' as '\''. Safe for any byte string.
std::string shellQuote(const std::string& text);

// Replaces every {key} of `values` in `command` by shellQuote(value). Other braces
// (${VAR}, awk '{print}') are left as they are.
std::string substitutePlaceholders(const std::string& command,
                                   const std::map<std::string, std::string>& values);

struct CommandOutcome {
  int exitStatus = -1;  // the exit status, or -1 when killed by a signal
  int signal = 0;       // the signal that ended it, or 0
  bool timedOut = false;
  std::string stderrLastLine;  // its last non-empty line on stderr (at most 200 characters)
  bool ok() const { return exitStatus == 0 && !timedOut; }
  std::string describe() const;  // "exited with status 3: <last line>", "timed out after ..."
};

// Runs `/bin/sh -c command` in `workDir` (stdin /dev/null, stdout discarded, stderr
// kept), in this process's environment with `environment`'s variables set (replacing
// any of the same name). After timeoutSeconds its whole process group is killed. Throws
// std::runtime_error only when the shell cannot be started.
CommandOutcome runShellCommand(const std::string& command, const std::string& workDir,
                               double timeoutSeconds,
                               const std::map<std::string, std::string>& environment = {});

}  // namespace phongdiff::report
