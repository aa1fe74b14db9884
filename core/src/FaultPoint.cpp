#include "FaultPoint.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "phongdiff/core/InputError.hpp"

namespace phongdiff::core {

void faultPoint(const char* step, const std::string& path) {
  static const char* const kSpec = std::getenv("PHONGDIFF_FAULT");
  if (kSpec == nullptr) return;
  const std::string text(kSpec);
  const std::size_t at = text.find('@');
  if (at == std::string::npos) return;
  const std::string action = text.substr(0, at);
  const std::string name = std::filesystem::path(path).filename().string();
  if (text.substr(at + 1) != std::string(step) + ":" + name) return;
  if (action == "fail")
    throw core::InputError(path, "", std::string("cannot write: ") + std::strerror(ENOSPC));
  if (action == "kill") ::raise(SIGKILL);
  if (action == "pause") {
    if (const char* ready = std::getenv("PHONGDIFF_FAULT_READY")) {
      const std::string temp = std::string(ready) + ".part";
      std::ofstream(temp) << ::getpid() << "\n";
      std::filesystem::rename(temp, ready);  // the test sees the whole pid or nothing
    }
    for (;;) ::pause();  // the stop signals go to the cleanup thread, which ends the process
  }
}

}  // namespace phongdiff::core
