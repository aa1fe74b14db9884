#pragma once
// Pixel-by-pixel comparison of two renders (docs/metrics.md).
// Values are taken as they are in [0, 1]; a NaN/Inf channel value counts as error 1.
#include <optional>

#include <nlohmann/json.hpp>

#include "phongdiff/compare/DifferenceClasses.hpp"
#include "phongdiff/compare/Figures.hpp"
#include "phongdiff/scene/Image.hpp"

namespace phongdiff::compare {

struct CompareOptions {
  // 0: off. PX > 0: pixels whose centre lies within PX pixels of a coverage edge of
  // either image (Chebyshev distance <= PX - 1 from an edge pixel, see EdgeMask.hpp)
  // are left out of the `tolerant` figures.
  int edge_tolerance_px = 0;
};

struct Metrics {
  int width = 0;
  int height = 0;
  // all.mse == 0, all.coverage_mismatch == 0, all.non_finite == 0 (triangle ids are
  // not compared: see classes.visibility).
  bool identical = false;
  long covered_a = 0;  // pixels with alpha > 0.5 in a
  long covered_b = 0;
  int edge_tolerance_px = 0;
  long excluded_pixels = 0;   // left out of `tolerant`
  Figures all;                // over all pixels
  Figures tolerant;           // over the pixels not excluded; equals `all` when PX == 0
  DifferenceClasses classes;  // all pixels, sorted by the cause of their difference
  // structuralSimilarity(a, b) (StructuralSimilarity.hpp); empty when a side is below
  // kSsimMinSide or an RGB value is NaN/Inf (JSON null).
  std::optional<double> ssim;

  // all's Figures keys at the top level, plus width, height, identical, covered_a,
  // covered_b, edge_tolerance_px, excluded_pixels, ssim, tolerant {Figures keys} and
  // classes {DifferenceClasses::toJson()}.
  nlohmann::json toJson() const;
};

// Throws scene::InputError("image sizes differ: 512x512 vs 256x256") when the sizes
// differ and scene::InputError on a negative edge tolerance.
Metrics computeMetrics(const scene::Image& a, const scene::Image& b,
                       const CompareOptions& options = {});

}  // namespace phongdiff::compare
