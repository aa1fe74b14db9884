#include "SelfExecutable.hpp"

#include <filesystem>
#include <system_error>

namespace phongdiff::app {

std::string selfExecutable(const std::string& argv0) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) return self.string();
  if (argv0.find('/') == std::string::npos) return {};
  const fs::path absolute = fs::absolute(argv0, ec);
  return ec ? std::string() : absolute.lexically_normal().string();
}

}  // namespace phongdiff::app
