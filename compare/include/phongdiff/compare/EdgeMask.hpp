#pragma once
// Which pixels the edge tolerance leaves out (docs/metrics.md, "Edge tolerance").
#include <cstdint>
#include <vector>

#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

// Covered: alpha > 0.5 (NaN: not covered). Edge pixel: a pixel whose coverage differs from one of
// its 4-neighbours in a or in b (both sides of a silhouette are edge pixels). Returns one byte per
// pixel (row-major), 1 = excluded: Chebyshev distance <= px - 1 from an edge pixel, so px = 0
// excludes nothing and px = 1 exactly the edge pixels. Sizes must match.
std::vector<std::uint8_t> edgeExclusionMask(const core::Image& a, const core::Image& b, int px);

}  // namespace phongdiff::compare
