#include "phongdiff/core/ThreadPool.hpp"

#include <immintrin.h>

namespace phongdiff::core {

namespace {

// Waits a little for `ready` before the caller sleeps: a frame calls run() three times
// within a millisecond, and a futex wake-up costs tens of microseconds each.
template <typename Ready>
bool spinFor(const Ready& ready) {
  for (int i = 0; i < ThreadPool::kSpinIterations; ++i) {
    if (ready()) return true;
    _mm_pause();
  }
  return ready();
}

}  // namespace

ThreadPool::ThreadPool(int threads) {
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { workerLoop(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_.store(true);
    generation_.fetch_add(1);
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::drain() {
  for (int i = next_.fetch_add(1); i < tasks_; i = next_.fetch_add(1)) task_(i);
}

void ThreadPool::runTasks(int tasks, TaskRef task) {
  if (workers_.empty()) {
    for (int i = 0; i < tasks; ++i) task(i);
    return;
  }
  // Published by the release of generation_; a worker reads them after acquiring it.
  task_ = task;
  tasks_ = tasks;
  next_.store(0, std::memory_order_relaxed);
  busy_.store(static_cast<int>(workers_.size()), std::memory_order_relaxed);
  bool sleeping = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    generation_.fetch_add(1, std::memory_order_release);
    sleeping = sleepers_ > 0;
  }
  if (sleeping) wake_.notify_all();
  drain();
  const auto done = [this] { return busy_.load(std::memory_order_acquire) == 0; };
  if (!spinFor(done)) {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, done);
  }
}

void ThreadPool::workerLoop() {
  unsigned long seen = 0;
  for (;;) {
    const auto started = [&] { return generation_.load(std::memory_order_acquire) != seen; };
    if (!spinFor(started)) {
      std::unique_lock<std::mutex> lock(mutex_);
      ++sleepers_;
      wake_.wait(lock, started);
      --sleepers_;
    }
    if (stop_.load()) return;
    seen = generation_.load(std::memory_order_acquire);
    drain();
    if (busy_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      // Under the lock, so that the caller cannot miss it between its test and its wait.
      std::lock_guard<std::mutex> lock(mutex_);
      done_.notify_one();
    }
  }
}

}  // namespace phongdiff::core
