#pragma once
// The exit codes of phongdiff, and the one place where a failure becomes one.
#include <string>

namespace phongdiff::app {

enum ExitCode : int {
  kExitOk = 0,
  kExitOutsideThresholds = 1,
  kExitBadInput = 2,             // the input, an option or an output location: the user's to fix
  kExitRendererUnavailable = 3,  // a renderer cannot run on this machine (no OSMesa context)
  kExitInternalError = 4,        // a fault of phongdiff itself: a bug to report
};

// Call inside a catch block: prints the exception in flight as one line on stderr,
// "phongdiff: ...", and returns its exit code.
int reportCurrentException();

// `text` on one line: line breaks and other control characters (from a library's
// message or a file name) become spaces, trailing blanks are dropped.
std::string oneLine(std::string text);

}  // namespace phongdiff::app
