#pragma once
// The separable filters of ꟻLIP for one number of pixels per degree: the contrast
// sensitivity filters of the colour pipeline and the Gaussian derivative filters of the edge
// and point detectors (docs/flip.md, "How it is computed").
#include <vector>

namespace phongdiff::compare {

struct FlipFilters {
  // Colour: 2 spatialRadius + 1 taps each. Y and Cx are filtered by one normalised Gaussian
  // each; Cz's filter is a sum of two Gaussians, separated as cz1(x) cz1(y) + cz2(x) cz2(y).
  int spatialRadius = 0;
  std::vector<float> y, cx, cz1, cz2;
  // Features: 2 featureRadius + 1 taps of a Gaussian (sum 1) and its first and second
  // derivatives (positive and negative weights each summing to 1 and -1).
  int featureRadius = 0;
  std::vector<float> gauss, edge, point;

  int maxRadius() const { return spatialRadius > featureRadius ? spatialRadius : featureRadius; }
};

// Throws core::InputError when ppd is not finite or outside
// [kMinPixelsPerDegree, kMaxPixelsPerDegree] (FlipOptions.hpp).
FlipFilters flipFilters(float ppd);

}  // namespace phongdiff::compare
