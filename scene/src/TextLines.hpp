#pragma once
// Private helpers of the OBJ and OFF readers: a line cursor over text in memory
// and number parsing with std::from_chars (streams are several times slower on h3).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace phongdiff::scene::detail {

inline bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

// Lines of `text` one after the other, numbered from 1, with '#' comments cut off.
class TextLines {
 public:
  explicit TextLines(std::string_view text) : text_(text) {}

  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    line = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    ++number_;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    first_ = number_;
    return true;
  }

  // next(), but a line whose last non-blank character (comment cut off) is '\' goes on
  // with the next line, as OBJ allows: the '\' and the line end read as one blank.
  // place() names the first of the lines. Joined lines are copied into a buffer reserved
  // at once, so that it holds at most the statement's bytes (plus one).
  bool nextJoined(std::string_view& line) {
    if (!next(line)) return false;
    std::string_view probe = line;
    if (!continues(probe)) return true;
    const int first = number_;
    // Walked twice: first for the size, then to copy.
    const std::size_t pos = pos_;
    std::size_t bytes = 0;
    for (std::string_view piece = line;;) {
      const bool more = continues(piece);
      bytes += piece.size() + 1;
      if (!more || !next(piece)) break;
    }
    pos_ = pos;
    number_ = first;
    if (bytes > joined_.capacity()) {
      joined_ = std::string();  // reserved from empty: exact, where growing may double
      joined_.reserve(bytes);
    }
    joined_.clear();
    for (std::string_view piece = line;;) {
      const bool more = continues(piece);
      joined_.append(piece).append(1, ' ');
      if (!more || !next(piece)) break;
    }
    line = joined_;
    first_ = first;
    return true;
  }

  int number() const { return number_; }
  std::string place() const { return "line " + std::to_string(first_); }

 private:
  // Drops the trailing blanks of `line` and, when it goes on, its final '\'.
  static bool continues(std::string_view& line) {
    while (!line.empty() && isSpace(line.back())) line.remove_suffix(1);
    if (line.empty() || line.back() != '\\') return false;
    line.remove_suffix(1);
    return true;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  int number_ = 0;
  int first_ = 0;  // the line place() names
  std::string joined_;
};

// Next whitespace-separated token of `line` (consumed), empty at the end.
inline std::string_view nextToken(std::string_view& line) {
  std::size_t i = 0;
  while (i < line.size() && isSpace(line[i])) ++i;
  std::size_t j = i;
  while (j < line.size() && !isSpace(line[j])) ++j;
  const std::string_view token = line.substr(i, j - i);
  line.remove_prefix(j);
  return token;
}

// The whole token as a finite double, or nothing.
inline std::optional<double> parseDouble(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);  // from_chars rejects a leading '+'
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// The whole token as an integer, or nothing.
inline std::optional<std::int64_t> parseInt(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

// Built with append: GCC 12 reports a false -Wrestrict for "'" + std::string(s) + "'".
inline std::string quoted(std::string_view s) {
  std::string q;
  q.reserve(s.size() + 2);
  q.append(1, '\'').append(s).append(1, '\'');
  return q;
}

}  // namespace phongdiff::scene::detail
