#include "Scratch.hpp"

#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace phongdiff::fuzz {

namespace {

std::string scratchRoot() {
  if (const char* tmp = std::getenv("TMPDIR"); tmp != nullptr && *tmp != '\0') return tmp;
  if (::access("/dev/shm", W_OK) == 0) return "/dev/shm";
  return std::filesystem::temp_directory_path().string();
}

struct ScratchDir {
  std::string path;
  ScratchDir() {
    std::string pattern = scratchRoot() + "/phongdiff_fuzz_XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error("cannot create a scratch directory from " + pattern);
    path = pattern;
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

}  // namespace

const std::string& scratchDir() {
  static const ScratchDir dir;
  return dir.path;
}

std::string writeScratchFile(const std::string& name, std::string_view bytes) {
  const std::string path = scratchDir() + "/" + name;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!f || std::fwrite(bytes.data(), 1, bytes.size(), f.get()) != bytes.size())
    throw std::runtime_error("cannot write the scratch file " + path);
  return path;
}

}  // namespace phongdiff::fuzz
