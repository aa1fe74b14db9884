#pragma once
// Pixel-by-pixel comparison of two renders (docs/metrics.md), made by compare()
// (Comparison.hpp). Values are taken as they are in [0, 1]; a NaN/Inf channel value counts
// as error 1.
#include <optional>

#include <nlohmann/json.hpp>

#include "phongdiff/compare/DifferenceClasses.hpp"
#include "phongdiff/compare/ErrorPercentiles.hpp"
#include "phongdiff/compare/Figures.hpp"
#include "phongdiff/compare/FlipFigures.hpp"
#include "phongdiff/compare/FlipRequest.hpp"
#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

struct CompareOptions {
  // 0: off. PX > 0: pixels whose centre lies within PX pixels of a coverage edge of
  // either image (Chebyshev distance <= PX - 1 from an edge pixel, see EdgeMask.hpp)
  // are left out of the `tolerant` figures.
  int edgeTolerancePx = 0;
  // Pixels whose error (max over R, G, B) is above it are counted (over_threshold_pixels).
  double overThreshold = kHalfStep;
  bool ssim = true;  // false: Metrics::ssim stays empty (it is the slowest figure)
  // Same size as the images, or nullptr: pixels whose R is > 0.5 are left out of every
  // figure (and of the error map's figures: flagged ErrorMap::kMasked).
  const core::Image* mask = nullptr;
  int threads = 0;  // 0: one per hardware thread; no figure depends on it
  // Pixels over over_threshold that are anti-aliased in either image (AntiAliasing.hpp) are
  // left out of over_threshold_pixels, counted in Metrics::antiAliasedPixels and flagged
  // ErrorMap::kAntiAliased.
  bool ignoreAa = false;
  // Also ꟻLIP (Flip.hpp): Metrics::flip and Comparison::flip. Its pooled figures leave the
  // masked pixels out; its map sees them, as the filters see every pixel.
  std::optional<FlipRequest> flip = std::nullopt;
};

struct Metrics {
  int width = 0;
  int height = 0;
  // all.mse == 0, all.coverage_mismatch == 0, all.non_finite == 0 (triangle ids are
  // not compared: see classes.visibility).
  bool identical = false;
  long coveredA = 0;  // pixels with alpha > 0.5 in a (masked pixels left out)
  long coveredB = 0;
  long maskedPixels = 0;  // left out of every figure by CompareOptions::mask
  int edgeTolerancePx = 0;
  long excludedPixels = 0;           // left out of `tolerant` (masked pixels not counted)
  double overThreshold = kHalfStep;  // CompareOptions::over_threshold
  bool ignoreAa = false;             // CompareOptions::ignoreAa
  long antiAliasedPixels = 0;        // left out of the over-threshold counts (masked ones not)
  Figures all;                       // over all pixels (but masked ones)
  Figures tolerant;                  // over the pixels not excluded; equals `all` when PX == 0
  DifferenceClasses classes;         // all pixels, sorted by the cause of their difference
  // Of the per-pixel error over the pixels of `all`; empty when there is none.
  std::optional<ErrorPercentiles> percentiles;
  // structuralSimilarity(a, b) (StructuralSimilarity.hpp); empty when switched off, when a
  // side is below kSsimMinSide or an RGB value is NaN/Inf (JSON null).
  std::optional<double> ssim;
  std::optional<FlipFigures> flip;  // with CompareOptions::flip

  // all's Figures keys at the top level, plus width, height, identical, covered_a,
  // covered_b, masked_pixels, edge_tolerance_px, excluded_pixels, over_threshold,
  // over_threshold_percent, percentiles {p50, p90, p99, p99_9} (or null), ssim, tolerant
  // {Figures keys} and classes {DifferenceClasses::toJson()}; with ignoreAa also ignore_aa
  // (true) and anti_aliased_pixels; with ꟻLIP, flip {FlipFigures::toJson()} (absent without,
  // so that such runs keep their bytes).
  nlohmann::json toJson() const;
};

}  // namespace phongdiff::compare
