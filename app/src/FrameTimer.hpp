#pragma once
// Frame times for --repeat: one warm-up frame, then N timed frames (docs/cli.md).
#include <functional>
#include <string>
#include <vector>

namespace phongdiff::app {

struct FrameTimes {
  std::vector<double> ms;  // one per timed frame
  double median() const;
  double min() const;
  std::string summary() const;  // "frame_ms median=1.234 min=1.100 n=10"
};

// Calls frame() once untimed, then n times timed; n = 0 times the single call.
FrameTimes timeFrames(int n, const std::function<void()>& frame);

}  // namespace phongdiff::app
