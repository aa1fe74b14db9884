#include "phongdiff/core/MemoryBudget.hpp"

#include <unistd.h>

#include <atomic>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

#include "phongdiff/core/InputError.hpp"

namespace phongdiff::core {

namespace {

std::atomic<std::uint64_t> gLimit{0};  // 0: not set, use the default

std::string& limitOption() {
  static std::string name;
  return name;
}

}  // namespace

std::uint64_t MemoryBudget::defaultBytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long pageSize = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || pageSize <= 0) return std::uint64_t(4) << 30;  // unknown: 4 GiB
  return product(static_cast<std::uint64_t>(pages), static_cast<std::uint64_t>(pageSize)) / 4;
}

std::uint64_t MemoryBudget::limit() {
  const std::uint64_t set = gLimit.load(std::memory_order_relaxed);
  return set != 0 ? set : defaultBytes();
}

void MemoryBudget::setLimit(std::uint64_t bytes) {
  gLimit.store(bytes, std::memory_order_relaxed);
}

void MemoryBudget::setLimitOption(const std::string& name) {
  limitOption() = name;
}

void MemoryBudget::require(std::uint64_t bytes, const std::string& what, const std::string& file,
                           const std::string& place) {
  const std::uint64_t max = limit();
  if (bytes <= max) return;
  const std::string message = "needs " + formatBytes(bytes) + " for " + what +
                              ", above the memory limit of " + formatBytes(max) +
                              (limitOption().empty() ? "" : " (" + limitOption() + ")");
  if (file.empty()) throw InputError(place.empty() ? message : place + ": " + message);
  throw InputError(file, place, message);
}

std::uint64_t MemoryBudget::product(std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
  if (a != 0 && b > kMax / a) return kMax;
  const std::uint64_t ab = a * b;
  if (ab != 0 && c > kMax / ab) return kMax;
  return ab * c;
}

std::string formatBytes(std::uint64_t bytes) {
  static const char* const kUnits[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double v = static_cast<double>(bytes);
  int unit = 0;
  while (v >= 1024.0 && unit < 6) {
    v /= 1024.0;
    ++unit;
  }
  char buf[32];
  if (unit == 0)
    std::snprintf(buf, sizeof buf, "%llu B", static_cast<unsigned long long>(bytes));
  else
    std::snprintf(buf, sizeof buf, v < 10 ? "%.1f %s" : "%.0f %s", v, kUnits[unit]);
  return buf;
}

std::uint64_t parseBytes(const std::string& text) {
  double value = 0.0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  const auto r = std::from_chars(begin, end, value);
  if (r.ec != std::errc() || !std::isfinite(value) || value <= 0.0) return 0;
  std::string suffix(r.ptr, end);
  for (char& ch : suffix) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  if (suffix.size() >= 2 && suffix.compare(suffix.size() - 2, 2, "IB") == 0)
    suffix.resize(suffix.size() - 2);
  else if (!suffix.empty() && suffix.back() == 'B')
    suffix.pop_back();
  double scale = 1.0;
  if (suffix == "K")
    scale = 1024.0;
  else if (suffix == "M")
    scale = 1024.0 * 1024.0;
  else if (suffix == "G")
    scale = 1024.0 * 1024.0 * 1024.0;
  else if (suffix == "T")
    scale = 1024.0 * 1024.0 * 1024.0 * 1024.0;
  else if (!suffix.empty())
    return 0;
  const double bytes = value * scale;
  if (bytes < 1.0 || bytes >= 1.8e19) return 0;
  return static_cast<std::uint64_t>(bytes);
}

}  // namespace phongdiff::core
