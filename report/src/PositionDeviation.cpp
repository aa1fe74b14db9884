#include "PositionDeviation.hpp"

#include <algorithm>
#include <cmath>

namespace phongdiff::report {

namespace {

bool matches(const float* p, const float* q, double threshold) {
  for (int c = 0; c < 3; ++c)
    // Written so that NaN fails: every comparison with NaN is false.
    if (!(std::fabs(double(p[c]) - double(q[c])) <= threshold)) return false;
  return true;
}

// Whether `from`'s pixel (x, y) has a match in `in` within the radius.
bool hasMatch(const core::Image& from, const core::Image& in, int x, int y, int radius,
              double threshold) {
  const float* p = from.pixel(x, y);
  if (matches(p, in.pixel(x, y), threshold)) return true;  // the common case, first
  const int y0 = std::max(0, y - radius), y1 = std::min(in.height - 1, y + radius);
  const int x0 = std::max(0, x - radius), x1 = std::min(in.width - 1, x + radius);
  for (int yy = y0; yy <= y1; ++yy)
    for (int xx = x0; xx <= x1; ++xx)
      if (matches(p, in.pixel(xx, yy), threshold)) return true;
  return false;
}

}  // namespace

long countPositionDeviationFailures(const core::Image& a, const core::Image& b, int radius,
                                    double threshold, const std::vector<std::uint8_t>& excluded) {
  long failures = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * a.width + x;
      if (!excluded.empty() && excluded[i]) continue;
      if (!hasMatch(a, b, x, y, radius, threshold) || !hasMatch(b, a, x, y, radius, threshold))
        ++failures;
    }
  }
  return failures;
}

}  // namespace phongdiff::report
