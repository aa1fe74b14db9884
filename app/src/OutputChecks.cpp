#include "OutputChecks.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <unistd.h>

#include "phongdiff/core/InputError.hpp"

namespace phongdiff::app {

namespace fs = std::filesystem;
using core::InputError;

void checkOutputFile(const std::string& path, std::initializer_list<const char*> extensions) {
  const std::string ext = fs::path(path).extension().string();
  std::string expected;
  bool known = false;
  for (const char* e : extensions) {
    known = known || ext == e;
    expected += (expected.empty() ? "" : " or ") + std::string(e);
  }
  if (!known) throw InputError(path + ": expected an output file ending in " + expected);
  fs::path parent = fs::path(path).parent_path();
  if (parent.empty()) parent = ".";
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    throw InputError(path + ": output directory " + parent.string() + " is not a directory" +
                     (ec ? " (" + ec.message() + ")" : std::string()));
  if (access(parent.c_str(), W_OK) != 0)
    throw InputError(path + ": output directory " + parent.string() + " is not writable (" +
                     std::strerror(errno) + ")");
}

void checkNotAnInput(const std::string& output, const std::vector<std::string>& inputs) {
  std::error_code ec;
  for (const std::string& input : inputs) {
    if (input.empty()) continue;
    const bool same = fs::exists(output, ec) && fs::exists(input, ec)
                          ? fs::equivalent(output, input, ec)
                          : fs::weakly_canonical(output, ec) == fs::weakly_canonical(input, ec);
    if (same)
      throw InputError(output + ": is also an input of this run (" + input +
                       "); expected a different output file");
  }
}

void checkNoneIsAnInput(const std::string& dir, const std::vector<std::string>& names,
                        const std::vector<std::string>& inputs) {
  for (const std::string& name : names) checkNotAnInput((fs::path(dir) / name).string(), inputs);
}

}  // namespace phongdiff::app
