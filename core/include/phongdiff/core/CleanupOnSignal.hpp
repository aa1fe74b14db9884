#pragma once
// Removes the temporary files and staging directories of a run when the process is
// told to stop (SIGINT, SIGTERM, SIGHUP), so that an interrupted write leaves nothing
// behind. install() blocks those signals in the calling thread — call it first in
// main(), before any thread starts, so that every thread inherits the mask — and
// starts one thread that waits for them: the cleanup then runs as ordinary code
// (not in a signal handler), after which the process dies of the same signal.
// Without install(), registering is harmless and nothing happens on a signal.
#include <functional>
#include <string>

namespace phongdiff::core {

class CleanupOnSignal {
 public:
  static void install();

  // A path (file or directory tree) to remove on a signal. Once a signal has arrived,
  // add() blocks until the process ends, so that no file appears after the cleanup.
  static void add(const std::string& path);
  static void remove(const std::string& path);

  // Runs `step` (a rename that publishes a result, and its remove() calls) with the
  // registry locked, so that a signal's cleanup runs wholly before or wholly after it.
  static void publish(const std::function<void()>& step);
};

}  // namespace phongdiff::core
