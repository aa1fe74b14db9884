#pragma once
// The one comparison of two images: every figure, the per-pixel error map and the
// difference classes, from one call (docs/metrics.md). Verdicts, reports and pictures
// are made from a Comparison, never by walking the images again.
#include <nlohmann/json.hpp>

#include "phongdiff/compare/ByteImage.hpp"
#include "phongdiff/compare/ErrorMap.hpp"
#include "phongdiff/compare/Flip.hpp"
#include "phongdiff/compare/Metrics.hpp"
#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

struct Comparison {
  Metrics metrics;              // all figures (all pixels, edge-tolerant, per class, per channel)
  ErrorMap errors;              // per pixel: error, signed error, flags (the heatmaps' input)
  std::optional<FlipMap> flip;  // with CompareOptions::flip: the per-pixel ꟻLIP error
  nlohmann::json toJson() const { return metrics.toJson(); }
};

// Throws core::InputError("image sizes differ: 512x512 vs 256x256") when the sizes
// differ, and core::InputError on bad options (ꟻLIP's among them: flip()).
Comparison compare(const core::Image& a, const core::Image& b, const CompareOptions& options = {});
// The same of two 8-bit images (no triangle ids): bit for bit compare(toImage(a), toImage(b)),
// with a quarter of the images' memory.
Comparison compare(const ByteImage& a, const ByteImage& b, const CompareOptions& options = {});

}  // namespace phongdiff::compare
