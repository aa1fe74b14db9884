#pragma once
// HDR-FLIP's exposure range from the reference image (Andersson et al. 2021, section 4): the
// start exposure tone-maps the largest luminance, the stop exposure the median luminance, to
// kExposureTarget; one exposure per stop between them, at least two.
#include "FlipPass.hpp"
#include "phongdiff/compare/FlipFigures.hpp"
#include "phongdiff/compare/FlipOptions.hpp"

namespace phongdiff::compare {

// The curve coefficients of a tone mapper (FlipConstants.hpp's kToneCurves row).
const float* toneCurve(ToneMapper mapper);

// As the reference computes them, in float: the median is the value at index n / 2 of the
// sorted luminances. Where start or stop is not finite (the median or the largest luminance
// is not positive) count is 0: the reference then evaluates no exposure.
FlipExposures flipExposures(const FlipSource& reference, ToneMapper mapper);

}  // namespace phongdiff::compare
