#pragma once
// lround(scale.t(e) * 255), the colour of error e on a picture's 256-colour scale, without a
// log10 per pixel (a third of the heatmap's time on a 4096x4096 map). t is monotonic in e, and
// adjacent floats are far apart next to log10's rounding, so the index of a float is the number
// of thresholds (the least float reaching each index, found by bisection with t itself) at or
// below it: the same index, exactly, for every float. A table on the upper 16 bits of the float
// gives the index at the start of each bin; at most a few thresholds fall inside one bin.
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "ErrorScale.hpp"

namespace phongdiff::compare {

class ScaleIndex {
 public:
  explicit ScaleIndex(const ErrorScale& scale) : scale_(scale), start_(kBins) {
    // threshold_[k]: bits of the least float e >= 0 with index(e) >= k (+inf reaches 255).
    threshold_[0] = 0;
    for (int k = 1; k < 256; ++k) {
      std::uint32_t lo = threshold_[k - 1], hi = kInfinityBits;
      while (lo < hi) {
        const std::uint32_t mid = lo + (hi - lo) / 2;
        if (direct(std::bit_cast<float>(mid)) >= k)
          hi = mid;
        else
          lo = mid + 1;
      }
      threshold_[k] = lo;
    }
    int k = 0;
    for (std::uint32_t bin = 0; bin < kBins; ++bin) {
      const std::uint32_t first = bin << 16;
      while (k < 255 && threshold_[k + 1] <= first) ++k;
      start_[bin] = static_cast<std::uint8_t>(k);
    }
  }

  int operator()(float e) const {
    if (!(e > 0.0f)) return std::isnan(e) ? direct(e) : zero_;  // NaN, 0, negative
    const std::uint32_t v = std::bit_cast<std::uint32_t>(e);
    int k = start_[v >> 16];
    while (k < 255 && threshold_[k + 1] <= v) ++k;
    return k;
  }

  // The definition the table reproduces.
  int direct(float e) const { return static_cast<int>(std::lround(scale_.t(e) * 255)); }

 private:
  static constexpr std::uint32_t kBins = 1u << 15;  // the positive floats' upper 16 bits
  static constexpr std::uint32_t kInfinityBits = 0x7f800000u;

  ErrorScale scale_;
  std::array<std::uint32_t, 256> threshold_{};
  std::vector<std::uint8_t> start_;
  int zero_ = direct(0.0f);
};

}  // namespace phongdiff::compare
