#pragma once
// Restores the kernel chosen at start-up (scalar or AVX2) when a test that switches it ends.
#include "phongdiff/software/ShadingKernel.hpp"

namespace phongdiff::software {

class KernelGuard {
 public:
  KernelGuard() : saved_(shadingKernel()) {}
  ~KernelGuard() { setShadingKernel(saved_); }
  KernelGuard(const KernelGuard&) = delete;
  KernelGuard& operator=(const KernelGuard&) = delete;

 private:
  ShadingKernel saved_;
};

}  // namespace phongdiff::software
