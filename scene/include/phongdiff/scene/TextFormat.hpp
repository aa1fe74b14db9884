#pragma once
// printf-style formatting into a std::string, for the fixed-width lines of the printed
// summaries (compare's and explain's): one line, at most 511 characters.
#include <cstdarg>
#include <cstdio>
#include <string>

namespace phongdiff::scene {

std::string formatText(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

inline std::string formatText(const char* fmt, ...) {
  char buf[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  return buf;
}

}  // namespace phongdiff::scene
