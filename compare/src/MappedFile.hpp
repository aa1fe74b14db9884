#pragma once
// An image file mapped read-only instead of copied into memory: the page cache's pages are
// read where they lie, with no buffer of the file's size to clear, fill and copy into (for
// two 100 MB EXRs a tenth of a comparison, docs/compare-speed.md). The one thing a copy
// guards against and a mapping does not: another process truncating the file while it is
// read (the kernel then signals SIGBUS).
#include <cstddef>
#include <string>
#include <string_view>

namespace phongdiff::compare {

class MappedFile {
 public:
  // Opens and maps a regular file; its size counts in the memory budget like a read would.
  // Throws core::InputError(path, "", "cannot read: ...").
  explicit MappedFile(const std::string& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::string_view bytes() const { return {data_, size_}; }

 private:
  const char* data_ = nullptr;
  std::size_t size_ = 0;
  bool mapped_ = false;
  std::string copy_;  // the file read instead, where it cannot be mapped
};

}  // namespace phongdiff::compare
