#pragma once
// How much memory one run may use (--max-memory). Every allocation whose size comes
// from the input (image sizes, file header counts, mesh sizes, framebuffers) is checked
// against it before it is made, so that a small file cannot ask for gigabytes and a run
// that would not fit is refused up front (InputError, exit 2) rather than killed later.
#include <cstdint>
#include <string>

namespace phongdiff::core {

class MemoryBudget {
 public:
  // A quarter of physical memory: room for two runs side by side and the rest of the
  // machine (a CI runner usually does more than one thing).
  static std::uint64_t defaultBytes();

  // The process-wide budget; defaultBytes() until set (once, by the command line).
  static std::uint64_t limit();
  static void setLimit(std::uint64_t bytes);
  // The front end's name for the option that sets the limit (the command line's
  // "--max-memory"), which a refusal names so that the user knows what to raise; none
  // until set (once, before any thread starts): this library names no flag.
  static void setLimitOption(const std::string& name);

  // Throws InputError(file, place, "needs N for WHAT, above the memory limit of M
  // (OPTION)") when `bytes` exceeds the limit. `file` may be empty.
  static void require(std::uint64_t bytes, const std::string& what, const std::string& file = {},
                      const std::string& place = {});

  // a * b (* c) without wrapping: saturates at UINT64_MAX, which every limit refuses.
  static std::uint64_t product(std::uint64_t a, std::uint64_t b, std::uint64_t c = 1);
};

// "1.5 GiB", "12 MiB", "640 B": for messages.
std::string formatBytes(std::uint64_t bytes);

// "512M", "2G", "1.5GiB", "1000000" (bytes) -> bytes; 0 for a malformed text.
// Suffixes K, M, G, T (powers of 1024), with an optional "iB" or "B".
std::uint64_t parseBytes(const std::string& text);

}  // namespace phongdiff::core
