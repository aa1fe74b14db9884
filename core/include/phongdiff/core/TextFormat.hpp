#pragma once
// Text for people: printf-style formatting into a std::string (the fixed-width lines of
// the printed summaries: one line, at most 511 characters), and image sizes as text.
#include <cstdarg>
#include <cstdio>
#include <string>

namespace phongdiff::core {

std::string formatText(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

inline std::string formatText(const char* fmt, ...) {
  char buf[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  return buf;
}

// "512x256": how every message and file names an image size.
inline std::string sizeText(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

}  // namespace phongdiff::core
