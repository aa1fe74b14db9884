#pragma once
// dEQP-style position deviation (docs/verdicts.md, "position_deviation").
#include <cstdint>
#include <vector>

#include "phongdiff/core/Image.hpp"

namespace phongdiff::report {

// Pixels (x, y) where a's pixel has no pixel of b within `radius` (Chebyshev, clipped at
// the image border) whose R, G and B are each within `threshold` of it, or b's pixel none
// of a's: dEQP's intThresholdPositionDeviationCompare, both ways. A NaN/Inf value matches
// nothing. Pixels with `excluded[i] != 0` are not counted (an empty mask excludes none).
long countPositionDeviationFailures(const core::Image& a, const core::Image& b, int radius,
                                    double threshold, const std::vector<std::uint8_t>& excluded);

}  // namespace phongdiff::report
