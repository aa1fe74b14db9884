#pragma once
// The pooled figures of a ꟻLIP map as the reference tool pools them (FlipFigures.hpp).
#include "phongdiff/compare/Flip.hpp"

namespace phongdiff::compare {

// Fills mean, the weighted percentiles, min, max and the histogram of `figures` from `map`,
// leaving out the pixels whose R is above 0.5 in `mask` (same size as the map) when given.
void poolFlipMap(const FlipMap& map, FlipFigures& figures, const core::Image* mask = nullptr);

}  // namespace phongdiff::compare
