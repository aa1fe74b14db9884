#include "phongdiff/report/Shard.hpp"

#include <charconv>

#include "phongdiff/core/OptionError.hpp"

namespace phongdiff::report {

Shard Shard::parse(const std::string& text) {
  const auto bad = [&text](const std::string& why) {
    return core::OptionError("shard", "expected I/N with 0 <= I < N (I counts from 0), " + why +
                                          ", got '" + text.substr(0, 40) + "'");
  };
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw bad("no '/'");
  Shard s;
  const char* b = text.data();
  const char* e = b + text.size();
  const auto i = std::from_chars(b, b + slash, s.index);
  const auto n = std::from_chars(b + slash + 1, e, s.count);
  if (i.ec != std::errc() || i.ptr != b + slash || n.ec != std::errc() || n.ptr != e)
    throw bad("not two integers");
  if (s.count < 1 || s.count > 10000) throw bad("N must be 1..10000");
  if (s.index < 0 || s.index >= s.count) throw bad("I must be below N");
  return s;
}

}  // namespace phongdiff::report
