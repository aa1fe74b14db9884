#pragma once
// Runs work(band) for band = 0 .. bands-1 on every hardware thread (the caller's among
// them). Bands are taken in turn from a counter, so the split does not depend on timing
// when each band writes only its own results; the caller merges them in band order.
#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace phongdiff::compare {

template <typename Work>
void forEachBand(int bands, Work&& work) {
  const int threads =
      std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, std::max(1, bands));
  std::atomic<int> next{0};
  auto run = [&] {
    for (int band = next++; band < bands; band = next++) work(band);
  };
  {
    std::vector<std::jthread> pool;
    pool.reserve(static_cast<std::size_t>(threads - 1));
    for (int t = 1; t < threads; ++t) pool.emplace_back(run);
    run();
  }
}

}  // namespace phongdiff::compare
