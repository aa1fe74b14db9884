#include "phongdiff/core/AtomicFile.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "FaultPoint.hpp"
#include "phongdiff/core/AtomicFile.hpp"
#include "phongdiff/core/CleanupOnSignal.hpp"
#include "phongdiff/core/InputError.hpp"

namespace phongdiff::core {

namespace {

std::string tempPathFor(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path target(path);
  // Same directory so that rename() is atomic (never across file systems); a short
  // hidden name of its own, so that a name near NAME_MAX still has a temp file, with
  // the target's extension for encoders that choose by name.
  std::string name(".phongdiff-tmp-");
  name.append(std::to_string(::getpid())).append("-").append(std::to_string(counter++));
  name.append(target.extension().string().substr(0, 16));
  return (target.parent_path() / name).string();
}

[[noreturn]] void fail(const std::string& path, int error) {
  throw core::InputError(path, "", std::string("cannot write: ") + std::strerror(error));
}

// Removes the temp file unless released (after the rename), also on SIGINT/SIGTERM.
class TempFile {
 public:
  explicit TempFile(std::string p) : path_(std::move(p)) { CleanupOnSignal::add(path_); }
  ~TempFile() {
    if (path_.empty()) return;
    ::unlink(path_.c_str());
    CleanupOnSignal::remove(path_);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  void release() { path_.clear(); }

 private:
  std::string path_;
};

}  // namespace

void writeAtomic(const std::string& path, const std::function<void(const std::string&)>& fill) {
  if (std::filesystem::path(path).filename().empty()) fail(path, EISDIR);
  const std::string temp = tempPathFor(path);
  TempFile guard(temp);  // registered before it exists: a signal can come at any time
  // Created here, not by the encoder, so that a bad directory gives a clear errno.
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    const int error = errno;
    guard.release();
    CleanupOnSignal::remove(temp);
    fail(path, error);
  }
  ::close(fd);
  faultPoint("write", path);
  fill(temp);
  faultPoint("rename", path);
  CleanupOnSignal::publish([&] {
    if (std::rename(temp.c_str(), path.c_str()) != 0) fail(path, errno);
    CleanupOnSignal::remove(temp);
    guard.release();
  });
}

void writeTextFileAtomic(const std::string& path, const std::string& text) {
  writeFileAtomic(path, std::vector<unsigned char>(text.begin(), text.end()));
}

void writeFileAtomic(const std::string& path, const std::vector<unsigned char>& bytes) {
  writeAtomic(path, [&](const std::string& temp) {
    const int fd = ::open(temp.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd < 0) fail(path, errno);
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const int error = n < 0 ? errno : EIO;
        ::close(fd);
        fail(path, error);
      }
      done += static_cast<std::size_t>(n);
    }
    if (::close(fd) != 0) fail(path, errno);
  });
}

}  // namespace phongdiff::core
