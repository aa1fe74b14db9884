#include "phongdiff/compare/ScaleBar.hpp"

#include <algorithm>
#include <cmath>

#include "phongdiff/core/TextFormat.hpp"

namespace phongdiff::compare {

std::string formatTick(double value) {
  if (value == 0.0) return "0";
  const double mag = std::fabs(value);
  if (mag >= 1e-3 && mag < 1000.0) return core::formatText("%.3g", value);
  int exponent = static_cast<int>(std::floor(std::log10(mag)));
  double mantissa = value / std::pow(10.0, exponent);
  mantissa = std::round(mantissa * 10.0) / 10.0;  // two significant digits
  if (std::fabs(mantissa) >= 10.0) {
    mantissa /= 10.0;
    ++exponent;
  }
  std::string m = core::formatText("%.1f", mantissa);
  if (m.size() > 2 && m.compare(m.size() - 2, 2, ".0") == 0) m.resize(m.size() - 2);
  return m + "e" + std::to_string(exponent);
}

std::vector<double> linearTicks(double full) {
  if (!(full > 0.0) || !std::isfinite(full)) return {0.0};
  const double raw = full / 4.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  const double step = (norm < 1.5 ? 1.0 : norm < 3.5 ? 2.0 : norm < 7.5 ? 5.0 : 10.0) * mag;
  std::vector<double> ticks;
  // Multiply rather than add so ticks are as exact as the step.
  for (int k = 0; k * step <= full * (1.0 + 1e-9); ++k) ticks.push_back(k * step);
  return ticks;
}

std::vector<double> logTicks(double lo, double hi) {
  if (!(lo > 0.0) || !(hi > lo)) return {hi > 0.0 ? hi : 1.0};
  const double eps = 1e-9;
  const int first = static_cast<int>(std::ceil(std::log10(lo) - eps));
  const int last = static_cast<int>(std::floor(std::log10(hi) + eps));
  const int stride = last - first > 8 ? 2 : 1;  // keep labels apart on tall ranges
  std::vector<double> ticks;
  for (int k = first; k <= last; k += stride) ticks.push_back(std::pow(10.0, k));
  if (ticks.size() < 2) {
    ticks.insert(ticks.begin(), lo);
    ticks.push_back(hi);
    std::sort(ticks.begin(), ticks.end());
    ticks.erase(std::unique(ticks.begin(), ticks.end(),
                            [](double x, double y) { return std::fabs(x - y) <= 1e-9 * y; }),
                ticks.end());
  }
  return ticks;
}

}  // namespace phongdiff::compare
