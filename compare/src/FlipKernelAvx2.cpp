// The AVX2 + FMA ꟻLIP kernel: eight floats per lane (compiled with -mavx2 -mfma alone;
// chosen at run time by FlipKernels.cpp).
#include "FlipAvx2Lane.hpp"
#include "FlipKernelImpl.hpp"

namespace phongdiff::compare {

const FlipKernels& avx2FlipKernels() {
  return kernelsFor<Avx2Lane>("avx2");
}

}  // namespace phongdiff::compare
