#include "AtomicWrite.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "phongdiff/scene/InputError.hpp"

namespace phongdiff::compare {

namespace {

std::string tempPathFor(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path target(path);
  // Same directory so that rename() is atomic (never across file systems).
  // Built with append: GCC 12 warns falsely (-Wrestrict) on "." + std::string.
  std::string name(1, '.');
  name.append(target.stem().string()).append(".tmp");
  name.append(std::to_string(::getpid())).append("-").append(std::to_string(counter++));
  name.append(target.extension().string());
  return (target.parent_path() / name).string();
}

[[noreturn]] void fail(const std::string& path, int error) {
  throw scene::InputError(path, "", std::string("cannot write: ") + std::strerror(error));
}

// Removes the temp file unless released (after the rename).
class TempFile {
 public:
  explicit TempFile(std::string p) : path_(std::move(p)) {}
  ~TempFile() {
    if (!path_.empty()) ::unlink(path_.c_str());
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
  // Created here, not by the encoder, so that a bad directory gives a clear errno.
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, errno);
  ::close(fd);
  TempFile guard(temp);
  fill(temp);
  if (std::rename(temp.c_str(), path.c_str()) != 0) fail(path, errno);
  guard.release();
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

}  // namespace phongdiff::compare
