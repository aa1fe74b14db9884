#include "phongdiff/software/ShadingKernel.hpp"

#include <atomic>
#include <cstdlib>
#include <cstring>

namespace phongdiff::software {

namespace {

ShadingKernel initialKernel() {
  const char* env = std::getenv("PHONGDIFF_SHADING_KERNEL");
  if (env != nullptr && std::strcmp(env, "scalar") == 0) return ShadingKernel::Scalar;
  return avx2Supported() ? ShadingKernel::Avx2 : ShadingKernel::Scalar;
}

std::atomic<ShadingKernel>& current() {
  static std::atomic<ShadingKernel> kernel{initialKernel()};
  return kernel;
}

}  // namespace

bool avx2Supported() {
  static const bool kSupported = __builtin_cpu_supports("avx2") != 0;
  return kSupported;
}

ShadingKernel shadingKernel() {
  return current().load(std::memory_order_relaxed);
}

void setShadingKernel(ShadingKernel kernel) {
  if (kernel == ShadingKernel::Avx2 && !avx2Supported()) kernel = ShadingKernel::Scalar;
  current().store(kernel, std::memory_order_relaxed);
}

}  // namespace phongdiff::software
