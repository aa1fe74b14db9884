#pragma once
// A fixed set of worker threads created once (in prepare()) and reused every frame.
// run() hands out task indices 0..tasks-1 to the workers and the calling thread and
// returns when all are done; which thread runs which task never affects a result.
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace phongdiff::core {

class ThreadPool {
 public:
  explicit ThreadPool(int threads);  // total threads including the caller, >= 1
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }
  // task(i) for i in 0..tasks-1. The task is referred to, not copied (a std::function
  // would allocate, every frame, for a lambda capturing more than two pointers).
  template <typename Task>
  void run(int tasks, const Task& task) {
    runTasks(tasks, {&task, [](const void* t, int i) { (*static_cast<const Task*>(t))(i); }});
  }

  // Pauses a thread spins for work (or the caller for the workers) before it sleeps.
  static constexpr int kSpinIterations = 4000;

 private:
  struct TaskRef {
    const void* object = nullptr;
    void (*call)(const void*, int) = nullptr;
    void operator()(int i) const { call(object, i); }
  };
  void runTasks(int tasks, TaskRef task);
  void workerLoop();
  void drain();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  TaskRef task_;
  int tasks_ = 0;
  std::atomic<int> next_{0};
  std::atomic<int> busy_{0};                  // workers still inside the current job
  std::atomic<unsigned long> generation_{0};  // bumped per job so that workers start exactly once
  std::atomic<bool> stop_{false};
  int sleepers_ = 0;  // workers waiting on wake_ (under mutex_)
};

}  // namespace phongdiff::core
