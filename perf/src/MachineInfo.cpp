#include "MachineInfo.hpp"

#include <sys/utsname.h>

#include <fstream>
#include <string>
#include <thread>

namespace phongdiff::perf {

namespace {

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(colon + 2);
    }
  return "unknown";
}

// The widest vector ISA the compiler was allowed to use for this build (the software
// renderer's; llvmpipe picks its own at run time and names it in its description).
const char* buildIsa() {
#if defined(__AVX512F__)
  return "x86-64 AVX-512";
#elif defined(__AVX2__)
  return "x86-64 AVX2";
#elif defined(__AVX__)
  return "x86-64 AVX";
#elif defined(__SSE4_2__)
  return "x86-64 SSE4.2";
#elif defined(__x86_64__)
  return "x86-64 SSE2 (baseline)";
#elif defined(__aarch64__)
  return "AArch64 NEON";
#else
  return "unknown";
#endif
}

}  // namespace

nlohmann::json machineInfo() {
  utsname u{};
  uname(&u);
  return {{"cpu", cpuModel()},
          {"hardware_threads", std::thread::hardware_concurrency()},
          {"isa", buildIsa()},
          {"kernel", std::string(u.sysname) + " " + u.release},
          {"compiler", __VERSION__}};
}

}  // namespace phongdiff::perf
