#include "RenderThreads.hpp"

#include <algorithm>
#include <string>
#include <thread>

#include "phongdiff/core/OptionError.hpp"

namespace phongdiff::software {

int renderThreads(int requested) {
  constexpr int kMaxThreads = 256;
  if (requested < 0)
    throw core::OptionError(
        "threads",
        "expected a thread count >= 0 (0: all hardware threads), got " + std::to_string(requested));
  int threads = requested;
  if (threads == 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::min(threads, kMaxThreads);
}

}  // namespace phongdiff::software
