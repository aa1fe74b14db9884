// The scalar ꟻLIP kernel: one float per lane, powf, the reference's arithmetic.
#include "FlipKernelImpl.hpp"
#include "FlipScalarLane.hpp"

namespace phongdiff::compare {

const FlipKernels& scalarFlipKernels() {
  return kernelsFor<ScalarLane>("scalar");
}

}  // namespace phongdiff::compare
