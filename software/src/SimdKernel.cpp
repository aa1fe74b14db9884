#include "phongdiff/software/SimdKernel.hpp"

#include <cstdlib>
#include <cstring>

namespace phongdiff::software {

bool avx2Supported() {
  static const bool kSupported =
      __builtin_cpu_supports("avx2") != 0 && __builtin_cpu_supports("fma") != 0;
  return kSupported;
}

SimdKernel usableSimdKernel(SimdKernel kernel) {
  return kernel == SimdKernel::Avx2 && avx2Supported() ? SimdKernel::Avx2 : SimdKernel::Scalar;
}

SimdKernel defaultSimdKernel() {
  // The variable's name predates the choice covering every stage (docs/cli.md).
  static const SimdKernel kDefault = [] {
    const char* env = std::getenv("PHONGDIFF_SHADING_KERNEL");
    if (env != nullptr && std::strcmp(env, "scalar") == 0) return SimdKernel::Scalar;
    return usableSimdKernel(SimdKernel::Avx2);
  }();
  return kDefault;
}

}  // namespace phongdiff::software
