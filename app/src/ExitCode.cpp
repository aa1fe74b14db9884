#include "ExitCode.hpp"

#include <cstdio>
#include <string>

namespace phongdiff::app {

namespace {

// The command line's flag for a library's option: "case" is --case, "glsl_pow" --glsl-pow.
std::string flagOf(const std::string& option) {
  std::string flag = "--" + option;
  for (char& c : flag)
    if (c == '_') c = '-';
  return flag;
}

}  // namespace

int reportCurrentException() {
  const core::Failure failure = core::currentFailure();
  // A library's option error is said with our flag in front: the library names none.
  const std::string prefix = failure.option.empty() ? "" : flagOf(failure.option) + ": ";
  std::fprintf(stderr, "phongdiff: %s%s\n", prefix.c_str(), failure.message.c_str());
  return failure.exitCode();
}

}  // namespace phongdiff::app
