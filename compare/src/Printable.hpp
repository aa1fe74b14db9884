#pragma once
// Text from a file (names, a library's message quoting it) made safe for our one-line
// message: control bytes become \xNN, so a name cannot break the line or drive the
// terminal (UTF-8 stays as it is); long text is cut.
#include <cstdio>
#include <string>
#include <string_view>

namespace phongdiff::compare {

inline std::string printable(std::string_view text, std::size_t maxLength = 80) {
  std::string out;
  for (const char c : text.substr(0, maxLength)) {
    const auto b = static_cast<unsigned char>(c);
    if (b >= 0x20 && b != 0x7f) {
      out.push_back(c);
    } else {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", b);
      out.append(hex);
    }
  }
  if (text.size() > maxLength) out.append("...");
  return out;
}

}  // namespace phongdiff::compare
