#pragma once
// A fresh directory under the system temp dir for one test, removed afterwards.
#include <filesystem>
#include <string>

namespace phongdiff::scene::test {

class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // Writes `content` to name inside the directory and returns the full path.
  std::string write(const std::string& name, const std::string& content) const;
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

 private:
  std::filesystem::path dir_;
};

}  // namespace phongdiff::scene::test
