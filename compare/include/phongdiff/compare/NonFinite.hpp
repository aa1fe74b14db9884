#pragma once
// Pixels with a NaN or infinite channel. No renderer may write one for a scene the
// loader accepts; the command line checks every render before writing it.
#include "phongdiff/scene/Image.hpp"

namespace phongdiff::compare {

long countNonFinitePixels(const scene::Image& image);

}  // namespace phongdiff::compare
