#include "phongdiff/core/OutputDirectory.hpp"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>  // renameat2
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "FaultPoint.hpp"
#include "phongdiff/core/AtomicFile.hpp"
#include "phongdiff/core/CleanupOnSignal.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/OptionError.hpp"

namespace phongdiff::core {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStagingPrefix = ".phongdiff-staging-";

[[noreturn]] void fail(const std::string& path, const std::string& what, int error) {
  throw core::InputError(path, "", what + ": " + std::strerror(error));
}

// A directory phongdiff may replace: absent, empty, or one of its own output sets.
void checkReplaceable(const fs::path& target, const std::vector<std::string>& ownNames) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(target, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    fail(target.string(), "cannot use as output directory", ec.value());
  if (!fs::exists(status)) return;
  if (!fs::is_directory(status))
    throw core::InputError(target.string(), "",
                           "exists and is not a directory (expected an output directory)");
  if (fs::exists(target / OutputDirectory::kMarker, ec)) return;
  for (fs::directory_iterator it(target, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (std::find(ownNames.begin(), ownNames.end(), name) == ownNames.end())
      throw core::InputError(target.string(), "",
                             "is not a phongdiff output directory (it holds '" + name +
                                 "'); expected an absent or empty directory or an earlier "
                                 "output of phongdiff, which is replaced as a whole");
  }
  if (ec) fail(target.string(), "cannot read the output directory", ec.value());
}

// Staging directories of runs that were killed (SIGKILL, power loss) are removed by
// the next run in the same place; those of live processes are left alone.
void removeAbandonedStaging(const fs::path& parent) {
  std::error_code ec;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(kStagingPrefix, 0) != 0) continue;
    const long pid = std::strtol(name.c_str() + std::strlen(kStagingPrefix), nullptr, 10);
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
      std::error_code ignored;
      fs::remove_all(it->path(), ignored);
    }
  }
}

}  // namespace

OutputDirectory::OutputDirectory(const std::string& target,
                                 const std::vector<std::string>& ownNames)
    : target_(target) {
  fs::path t(target);
  if (t.filename().empty()) t = t.parent_path();  // "out/" names "out"
  if (t.empty()) throw core::OptionError("out", "expected a directory name, got ''");
  target_ = t.string();
  checkReplaceable(t, ownNames);
  fs::path parent = t.parent_path();
  if (parent.empty()) parent = ".";
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) fail(parent.string(), "cannot create the output directory's parent", ec.value());
  removeAbandonedStaging(parent);
  static std::atomic<unsigned> counter{0};
  staging_ = (parent / (std::string(kStagingPrefix) + std::to_string(::getpid()) + "-" +
                        std::to_string(counter++)))
                 .string();
  CleanupOnSignal::add(staging_);
  if (::mkdir(staging_.c_str(), 0755) != 0) {
    const int error = errno;
    CleanupOnSignal::remove(staging_);
    fail(target_, "cannot create a staging directory beside it", error);
  }
}

OutputDirectory::~OutputDirectory() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
  CleanupOnSignal::remove(staging_);
}

std::string OutputDirectory::file(const std::string& name) const {
  return (fs::path(staging_) / name).string();
}

void OutputDirectory::write(const std::string& name,
                            const std::function<void(const std::string&)>& writer) const {
  try {
    writer(file(name));
  } catch (const core::InputError& e) {
    std::string message = e.what();
    for (std::size_t at = message.find(staging_); at != std::string::npos;
         at = message.find(staging_, at + target_.size()))
      message.replace(at, staging_.size(), target_);
    throw core::InputError(message);
  }
}

void OutputDirectory::commit() {
  writeTextFileAtomic(file(kMarker),
                      "phongdiff output directory: replaced as a whole by each run\n");
  faultPoint("commit", target_);
  bool replaced = false;
  CleanupOnSignal::publish([&] {
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_NOREPLACE) == 0)
      return;
    const int first = errno;
    if (first != EEXIST && first != ENOTEMPTY) fail(target_, "cannot publish the outputs", first);
    // The target exists: swap it with the staged set in one step; the staging path
    // then holds the previous set, which is removed below.
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0)
      fail(target_, "cannot replace the previous outputs", errno);
    replaced = true;
  });
  committed_ = true;
  if (replaced) {
    faultPoint("replace", target_);
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
  CleanupOnSignal::remove(staging_);
}

}  // namespace phongdiff::core
