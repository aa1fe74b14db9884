#include "FlipKernels.hpp"

#include <cstdlib>
#include <cstring>

namespace phongdiff::compare {

bool flipAvx2Supported() {
  static const bool kSupported =
      __builtin_cpu_supports("avx2") != 0 && __builtin_cpu_supports("fma") != 0;
  return kSupported;
}

const FlipKernels& flipKernels() {
  static const FlipKernels& chosen = []() -> const FlipKernels& {
    const char* env = std::getenv("PHONGDIFF_FLIP_KERNEL");
    if ((env != nullptr && std::strcmp(env, "scalar") == 0) || !flipAvx2Supported())
      return scalarFlipKernels();
    return avx2FlipKernels();
  }();
  return chosen;
}

}  // namespace phongdiff::compare
