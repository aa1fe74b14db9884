#pragma once
// The text summary of a comparison that `phongdiff compare` and `check` print.
#include <optional>
#include <string>
#include <vector>

#include "phongdiff/compare/Comparison.hpp"

namespace phongdiff::compare {

// One figure group per line, without indentation or newline. The first line is the
// headline: the largest error among the pixels covered in both images (the shading error),
// or "identical images"; then coverage, the difference classes, all-pixel figures,
// percentiles, the pixels over the threshold, the signed figures ("A brighter in 97% of
// differing pixels: mean signed error +0.031"), the edge-tolerant figures when PX > 0, SSIM,
// non-finite and masked pixels when there are any. No verdict: thresholds are not known here.
std::vector<std::string> summaryLines(const Comparison& comparison);

// The pixel a summary points `phongdiff explain` at: the largest error of the shading
// class (same triangle, at least half an 8-bit step apart), else the largest error among
// the pixels covered in both; none when those are all equal.
struct WorstShadingPixel {
  int x = 0, y = 0;  // row 0 at the top
  double error = 0.0;
  bool sameTriangle = false;  // from the shading class (triangle ids known)
};
std::optional<WorstShadingPixel> worstShadingPixel(const Comparison& comparison);

// "worst shading pixel (12, 40), error 0.0123: phongdiff explain ..." for `command`, the
// explain command line of that pixel (the caller knows the scene and options).
std::string explainLine(const WorstShadingPixel& pixel, const std::string& command);

}  // namespace phongdiff::compare
