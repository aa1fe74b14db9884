#include "phongdiff/core/CleanupOnSignal.hpp"

#include <pthread.h>
#include <signal.h>

#include <algorithm>
#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>

namespace phongdiff::core {

namespace {

struct Registry {
  std::recursive_mutex mutex;
  std::vector<std::string> paths;
};

Registry& registry() {
  static Registry* r = new Registry;  // never destroyed: the waiting thread may outlive main
  return *r;
}

sigset_t stopSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  return set;
}

[[noreturn]] void waitAndCleanUp() {
  const sigset_t set = stopSignals();
  int signal = 0;
  while (sigwait(&set, &signal) != 0) {
  }
  Registry& r = registry();
  r.mutex.lock();  // held until the process ends: nothing publishes or registers after this
  for (const std::string& p : r.paths) {
    std::error_code ec;
    std::filesystem::remove_all(p, ec);
  }
  // Die of the signal itself, so that the parent sees how the process ended.
  ::signal(signal, SIG_DFL);
  pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
  ::raise(signal);
  std::_Exit(128 + signal);
}

}  // namespace

void CleanupOnSignal::install() {
  static std::once_flag once;
  std::call_once(once, [] {
    const sigset_t set = stopSignals();
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::thread(waitAndCleanUp).detach();
  });
}

void CleanupOnSignal::add(const std::string& path) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  r.paths.push_back(path);
}

void CleanupOnSignal::remove(const std::string& path) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  const auto it = std::find(r.paths.rbegin(), r.paths.rend(), path);
  if (it != r.paths.rend()) r.paths.erase(std::next(it).base());
}

void CleanupOnSignal::publish(const std::function<void()>& step) {
  std::lock_guard lock(registry().mutex);
  step();
}

}  // namespace phongdiff::core
