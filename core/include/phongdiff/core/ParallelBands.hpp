#pragma once
// The one thread pool of compare: runs work(band) for band = 0 .. bands-1 on every hardware
// thread (the caller's among them), or on at most `limit` threads. Bands are taken in turn
// from a counter, so the split does not depend on timing when each band writes only its own
// results; the caller merges them in band order. Work that keeps state per thread (buffers, a
// histogram) takes (band, worker) instead, worker in 0 .. bandThreads(bands, limit) - 1. Work
// must not throw (an exception on a pool thread would end the program): catch inside.
#include <algorithm>
#include <atomic>
#include <thread>
#include <type_traits>
#include <vector>

namespace phongdiff::core {

// The threads forEachBand(bands, work, limit) runs on: limit (> 0) or the hardware's,
// never more than the bands, at least 1.
inline int bandThreads(int bands, int limit = 0) {
  const int wanted = limit > 0 ? limit : static_cast<int>(std::thread::hardware_concurrency());
  return std::clamp(wanted, 1, std::max(1, bands));
}

template <typename Work>
void forEachBand(int bands, Work&& work, int limit = 0) {
  const int threads = bandThreads(bands, limit);
  std::atomic<int> next{0};
  auto run = [&](int worker) {
    for (int band = next++; band < bands; band = next++) {
      if constexpr (std::is_invocable_v<Work&, int, int>)
        work(band, worker);
      else
        work(band);
    }
  };
  std::vector<std::jthread> pool;
  pool.reserve(static_cast<std::size_t>(threads - 1));
  for (int t = 1; t < threads; ++t) pool.emplace_back(run, t);
  run(0);
}

}  // namespace phongdiff::core
