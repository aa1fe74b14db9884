#include "ExitCode.hpp"

#include <cstdio>

namespace phongdiff::app {

int reportCurrentException() {
  const core::Failure failure = core::currentFailure();
  std::fprintf(stderr, "phongdiff: %s\n", failure.message.c_str());
  return failure.exitCode();
}

}  // namespace phongdiff::app
