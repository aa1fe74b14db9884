#include "phongdiff/core/ThreadPool.hpp"

#include <atomic>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace phongdiff::core {
namespace {

TEST(ThreadPool, RunsEveryTaskExactlyOnce) {
  for (int threads : {1, 2, 5}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    for (int tasks : {0, 1, 3, 1000}) {
      std::vector<std::atomic<int>> runs(static_cast<std::size_t>(tasks));
      pool.run(tasks, [&runs](int i) { runs[static_cast<std::size_t>(i)]++; });
      for (int i = 0; i < tasks; ++i)
        EXPECT_EQ(runs[static_cast<std::size_t>(i)].load(), 1) << threads << " threads, task " << i;
    }
  }
}

TEST(ThreadPool, ReturnsOnlyWhenEveryTaskIsDone) {
  ThreadPool pool(3);
  for (int round = 0; round < 50; ++round) {
    std::atomic<int> done{0};
    pool.run(64, [&done](int) {
      std::this_thread::yield();
      done++;
    });
    ASSERT_EQ(done.load(), 64) << "round " << round;
  }
}

}  // namespace
}  // namespace phongdiff::core
