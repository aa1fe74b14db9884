#pragma once
// Per-pixel error of two renders, the input of the heatmap.
#include <cstdint>
#include <vector>

#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

struct ErrorMap {
  // Bits of `flags`.
  static constexpr std::uint8_t kCoveredA = 1;  // alpha > 0.5 in a
  static constexpr std::uint8_t kCoveredB = 2;
  static constexpr std::uint8_t kNonFinite = 4;  // a NaN/Inf value in a or b
  // Difference class (DifferenceClasses.hpp) where the bits above and the error do
  // not tell it; a pixel covered in both with neither bit and error > 0 is shading.
  static constexpr std::uint8_t kVisibility = 8;     // covered in both, other triangle
  static constexpr std::uint8_t kQuantization = 16;  // same triangle, 0 < error < kHalfStep
  // Left out of every figure by CompareOptions::mask (its error is still in `error`).
  static constexpr std::uint8_t kMasked = 32;
  // The signed error is negative (b brighter in the channel of the error); set when `signs`.
  static constexpr std::uint8_t kNegative = 64;
  // Over the threshold but anti-aliased in A or B (CompareOptions::ignoreAa): not counted.
  static constexpr std::uint8_t kAntiAliased = 128;

  int width = 0;
  int height = 0;
  bool ids = false;  // both images had triangle ids (otherwise no kVisibility bit is set)
  std::vector<float>
      error;  // per pixel max over R, G, B of |a - b| (non-finite -> 1), row 0 at top
  // per pixel, a - b of the channel with the largest |a - b| (0 where equal, +-1 where
  // non-finite, + when a is brighter); may be empty: compare() leaves it so and gives the
  // sign in `flags` instead (kNegative; |a - b| is `error`), 64 MB less at 4096x4096
  std::vector<float> signedErrors;
  std::vector<std::uint8_t> flags;  // per pixel; may be empty (a hand-made map: nothing marked)
  bool signs = false;               // flags carry kNegative (compare() sets it)
  bool antiAliasing = false;        // the anti-aliasing test ran (flags carry kAntiAliased)

  float maxError() const;  // 0 for an empty map
  // The signed errors are known: signedErrors is filled, or flags with `signs`.
  bool hasSignedErrors() const {
    const std::size_t n = error.size();
    return signedErrors.size() == n || (signs && flags.size() == n);
  }
  // a - b of pixel i as signedErrors holds it; hasSignedErrors() must hold.
  float signedError(std::size_t i) const {
    if (!signedErrors.empty()) return signedErrors[i];
    return (flags[i] & kNegative) ? -error[i] : error[i];
  }
};

// compare(a, b, {.ssim = false}).errors (Comparison.hpp), for callers that want the map only.
// Throws core::InputError("image sizes differ: WxH vs WxH").
ErrorMap errorMap(const core::Image& a, const core::Image& b);

}  // namespace phongdiff::compare
