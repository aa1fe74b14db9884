#pragma once
// Exact nearest-rank percentiles of the per-pixel error without sorting: the errors are
// floats >= 0, whose bit patterns order like their values, so a histogram of the upper 16
// bits (filled during the one pass, per thread) finds the bin of each rank, and one more
// walk over the error map, counting the lower 16 bits in those bins only, finds the value.
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <vector>

#include "phongdiff/compare/ErrorMap.hpp"
#include "phongdiff/compare/ErrorPercentiles.hpp"

namespace phongdiff::compare {

class ErrorHistogram {
 public:
  static constexpr std::size_t kBins = 1u << 16;

  ErrorHistogram() : counts_(kBins, 0) {}

  void add(float error) { ++counts_[std::bit_cast<std::uint32_t>(error) >> 16]; }

  void merge(const ErrorHistogram& other) {
    for (std::size_t i = 0; i < kBins; ++i) counts_[i] += other.counts_[i];
  }

  // Over the `n` pixels added (all histograms merged into this one); `map` is the error map
  // they came from, its pixels flagged kMasked left out as they were here.
  ErrorPercentiles percentiles(long n, const ErrorMap& map) const {
    // p50, p90, p99, p99.9 in tenths of a percent: the rank ceil(p / 100 * n) in integers.
    constexpr std::uint64_t kPerMille[4] = {500, 900, 990, 999};
    std::array<std::uint64_t, 4> rank{}, bin{}, below{};
    for (int q = 0; q < 4; ++q) {
      rank[q] =
          std::max<std::uint64_t>(1, (kPerMille[q] * static_cast<std::uint64_t>(n) + 999) / 1000);
      std::uint64_t cumulative = 0;
      std::size_t b = 0;
      while (cumulative + counts_[b] < rank[q]) cumulative += counts_[b++];
      bin[q] = b;
      below[q] = cumulative;
    }
    // The lower 16 bits of the errors in the four bins.
    std::vector<std::uint64_t> fine(4 * kBins, 0);
    const bool flagged = map.flags.size() == map.error.size();
    for (std::size_t i = 0; i < map.error.size(); ++i) {
      if (flagged && (map.flags[i] & ErrorMap::kMasked)) continue;
      const std::uint32_t v = std::bit_cast<std::uint32_t>(map.error[i]);
      for (int q = 0; q < 4; ++q)
        if ((v >> 16) == bin[q]) ++fine[q * kBins + (v & 0xffff)];
    }
    double value[4];
    for (int q = 0; q < 4; ++q) {
      std::uint64_t cumulative = below[q];
      std::size_t low = 0;
      while (cumulative + fine[q * kBins + low] < rank[q]) cumulative += fine[q * kBins + low++];
      value[q] = std::bit_cast<float>(static_cast<std::uint32_t>(bin[q] << 16 | low));
    }
    return {value[0], value[1], value[2], value[3]};
  }

 private:
  std::vector<std::uint64_t> counts_;
};

}  // namespace phongdiff::compare
