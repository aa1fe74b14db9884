#include "FrameTimer.hpp"

#include <algorithm>
#include <chrono>

#include "phongdiff/core/TextFormat.hpp"

namespace phongdiff::app {

double FrameTimes::median() const {
  if (ms.empty()) return 0.0;
  std::vector<double> s = ms;
  std::sort(s.begin(), s.end());
  const std::size_t k = s.size() / 2;
  return s.size() % 2 ? s[k] : 0.5 * (s[k - 1] + s[k]);
}

double FrameTimes::min() const {
  return ms.empty() ? 0.0 : *std::min_element(ms.begin(), ms.end());
}

std::string FrameTimes::summary() const {
  return core::formatText("frame_ms median=%.3f min=%.3f n=%zu", median(), min(), ms.size());
}

FrameTimes timeFrames(int n, const std::function<void()>& frame) {
  using Clock = std::chrono::steady_clock;
  FrameTimes t;
  const auto timed = [&] {
    const auto start = Clock::now();
    frame();
    t.ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  };
  if (n <= 0) {
    timed();
    return t;
  }
  frame();  // warm-up: first-touch allocation, shader JIT
  for (int i = 0; i < n; ++i) timed();
  return t;
}

}  // namespace phongdiff::app
