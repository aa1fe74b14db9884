#pragma once
// Pictures laid out in rows (check --terms-grid's figure): each row the pictures side by
// side, the rows one under the other, a gap of `gap` pixels of `fill` between them.
#include <vector>

#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

// Rows may differ in width and their pictures in height: the grid is as wide as the
// widest row, each row as tall as its tallest picture; the rest is `fill` (RGB, alpha 1).
core::Image gridOf(const std::vector<std::vector<core::Image>>& rows, int gap, const float fill[3]);

}  // namespace phongdiff::compare
