#pragma once
// The one mapping from a fault to what a user is told: every exception a run can end
// with falls into one kind, and each kind has one exit code (docs/cli.md). The command
// line prints the message and exits with the code; the Python module raises the kind's
// exception with the same message.
#include <string>

namespace phongdiff::core {

enum class FailureKind {
  BadInput,             // core::InputError (and a path the user gave that cannot be used)
  RendererUnavailable,  // core::RendererUnavailable
  Internal,             // anything else: misuse of an API, a bug to report
};

// The process exit codes of phongdiff.
inline constexpr int kExitOk = 0;
inline constexpr int kExitOutsideThresholds = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitRendererUnavailable = 3;
inline constexpr int kExitInternalError = 4;

struct Failure {
  FailureKind kind;
  std::string message;  // one line, without the program's name
  // For a core::OptionError, the library's name of the option ("shard"), which the front
  // end puts in front of the message as its own name of it (the CLI's --shard); else "".
  std::string option = {};
  int exitCode() const;
};

// Call inside a catch block: the exception in flight as a Failure.
Failure currentFailure();

// `text` on one line: line breaks and other control characters (from a library's message
// or a file name) become spaces, trailing blanks are dropped.
std::string oneLine(std::string text);

}  // namespace phongdiff::core
