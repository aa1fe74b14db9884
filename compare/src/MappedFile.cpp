#include "MappedFile.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/scene/MeshImport.hpp"

namespace phongdiff::compare {

MappedFile::MappedFile(const std::string& path) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below anyway.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw core::InputError(path, "", "cannot read: " + std::string(std::strerror(errno)));
  struct stat st {};
  std::string error;
  if (::fstat(fd, &st) != 0)
    error = std::strerror(errno);
  else if (!S_ISREG(st.st_mode))  // a directory, FIFO or device has no size and may never end
    error = "not a regular file";
  if (error.empty() && st.st_size > 0) {
    try {
      core::MemoryBudget::require(static_cast<std::uint64_t>(st.st_size), "reading the file", path);
    } catch (...) {
      ::close(fd);
      throw;
    }
    // Populated at once: one call faults the whole file in rather than a fault per page.
    void* p = ::mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ,
                     MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (p == MAP_FAILED) {  // some file systems cannot map: the file is read as before
      ::close(fd);
      copy_ = scene::readTextFile(path);
      data_ = copy_.data();
      size_ = copy_.size();
      return;
    }
    data_ = static_cast<const char*>(p);
    size_ = static_cast<std::size_t>(st.st_size);
    mapped_ = true;
  }
  ::close(fd);  // the mapping keeps the file
  if (!error.empty()) throw core::InputError(path, "", "cannot read: " + error);
}

MappedFile::~MappedFile() {
  if (mapped_) ::munmap(const_cast<char*>(data_), size_);
}

}  // namespace phongdiff::compare
