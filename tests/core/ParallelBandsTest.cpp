#include "phongdiff/core/ParallelBands.hpp"

#include <atomic>
#include <vector>

#include <gtest/gtest.h>

namespace phongdiff::core {
namespace {

TEST(ParallelBands, EveryBandRunsOnceOnAWorkerInRange) {
  for (int limit : {0, 1, 2, 7}) {
    const int bands = 37;
    const int workers = bandThreads(bands, limit);
    std::vector<std::atomic<int>> runs(bands);
    std::atomic<bool> workerInRange{true};
    forEachBand(
        bands,
        [&](int band, int worker) {
          runs[static_cast<std::size_t>(band)]++;
          if (worker < 0 || worker >= workers) workerInRange = false;
        },
        limit);
    for (int b = 0; b < bands; ++b) EXPECT_EQ(runs[static_cast<std::size_t>(b)].load(), 1);
    EXPECT_TRUE(workerInRange.load()) << "limit " << limit;
  }
}

TEST(ParallelBands, ThreadsAreTheLimitButNeverMoreThanTheBands) {
  EXPECT_EQ(bandThreads(10, 3), 3);
  EXPECT_EQ(bandThreads(2, 8), 2);
  EXPECT_EQ(bandThreads(0, 4), 1);
  EXPECT_GE(bandThreads(1000), 1);
}

}  // namespace
}  // namespace phongdiff::core
