#pragma once
// --shard I/N (docs/regress.md): case k of the suite (0-based, in file order) runs in
// shard k mod N. I is 0-based, like a CI matrix index that starts at 0.
#include <string>

namespace phongdiff::report {

struct Shard {
  int index = 0;
  int count = 1;
  bool selects(std::size_t caseIndex) const {
    return static_cast<int>(caseIndex % static_cast<std::size_t>(count)) == index;
  }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
  // "I/N" with 0 <= I < N <= 10000; throws core::InputError("--shard: ...") otherwise.
  static Shard parse(const std::string& text);
};

}  // namespace phongdiff::report
