#pragma once
// ꟻLIP, NVIDIA's perceptual difference of a test image against a reference image
// (Andersson et al., "FLIP: A Difference Evaluator for Alternating Images", HPG 2020;
// HDR-FLIP, EGSR 2021), computed as the reference implementation computes it (docs/flip.md):
// the same figures on the same files within the bounds docs/flip.md states.
#include <cstdint>
#include <string>
#include <vector>

#include "phongdiff/compare/FlipFigures.hpp"
#include "phongdiff/compare/FlipOptions.hpp"
#include "phongdiff/compare/PixelEncoding.hpp"
#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

// An image and what its values mean; `label` names it in messages (a path, "the GL image").
struct FlipImage {
  const core::Image& image;
  PixelEncoding encoding = PixelEncoding::Linear;
  std::string label;
};

// The per-pixel ꟻLIP error in [0, 1], row-major, row 0 at the top.
struct FlipMap {
  int width = 0;
  int height = 0;
  std::vector<float> values;
};

struct FlipResult {
  FlipFigures figures;
  FlipMap map;
};

// The memory flip() takes beside the two images, for a run's up-front --max-memory check; 0 for
// a ppd outside the accepted range (flip() refuses it).
std::uint64_t flipNeed(int width, int height, float ppd, int threads = 0);

// The mode options.mode gives, or the one FlipOptions describes for these encodings.
FlipMode flipModeFor(PixelEncoding reference, PixelEncoding test, const FlipOptions& options);

// ꟻLIP of `test` against `reference` (alpha is ignored). Throws core::InputError when the
// sizes differ, the image is empty, options.ppd is not finite or outside [kMinPixelsPerDegree,
// kMaxPixelsPerDegree], or an image has a NaN or infinite value in R, G or B ("LABEL: N
// non-finite pixels (the first at x X, y Y); ꟻLIP needs finite values").
FlipResult flip(const FlipImage& reference, const FlipImage& test, const FlipOptions& options = {});

}  // namespace phongdiff::compare
