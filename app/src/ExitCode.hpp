#pragma once
// Where a failure becomes the process's exit code and its one line on stderr; the kinds
// and their codes are core::Failure's (docs/cli.md).
#include "phongdiff/core/Failure.hpp"

namespace phongdiff::app {

// Call inside a catch block: prints the exception in flight as one line on stderr,
// "phongdiff: ...", and returns its exit code.
int reportCurrentException();

}  // namespace phongdiff::app
