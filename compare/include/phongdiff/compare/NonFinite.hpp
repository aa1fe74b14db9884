#pragma once
// Pixels with a NaN or infinite channel. No renderer may write one for a scene the
// loader accepts; the command line checks every render before writing it.
#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

long countNonFinitePixels(const core::Image& image);

}  // namespace phongdiff::compare
