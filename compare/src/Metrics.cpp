#include "phongdiff/compare/Metrics.hpp"

#include <cmath>

#include "FigureAccumulator.hpp"
#include "PixelError.hpp"
#include "phongdiff/compare/EdgeMask.hpp"
#include "phongdiff/compare/StructuralSimilarity.hpp"

namespace phongdiff::compare {

Metrics computeMetrics(const scene::Image& a, const scene::Image& b,
                       const CompareOptions& options) {
  requireSameSize(a, b);
  if (options.edge_tolerance_px < 0)
    throw scene::InputError("edge tolerance: expected a pixel count >= 0, got " +
                            std::to_string(options.edge_tolerance_px));
  const std::vector<std::uint8_t> excluded = edgeExclusionMask(a, b, options.edge_tolerance_px);
  FigureAccumulator all, tolerant;
  long covered_a = 0, covered_b = 0, excluded_pixels = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const float* pa = a.pixel(x, y);
      const float* pb = b.pixel(x, y);
      double error[3];
      for (int c = 0; c < 3; ++c) error[c] = channelError(pa[c], pb[c]);
      const bool ca = covered(a, x, y);
      const bool cb = covered(b, x, y);
      covered_a += ca;
      covered_b += cb;
      const bool mismatch = ca != cb;
      const bool non_finite = !pixelFinite(pa) || !pixelFinite(pb);
      all.add(x, y, error, mismatch, non_finite);
      if (excluded[static_cast<std::size_t>(y) * a.width + x]) {
        ++excluded_pixels;
      } else {
        tolerant.add(x, y, error, mismatch, non_finite);
      }
    }
  }
  Metrics m;
  m.all = all.finish();
  m.width = a.width;
  m.height = a.height;
  m.identical = m.all.mse == 0.0 && m.all.coverage_mismatch == 0 && m.all.non_finite == 0;
  m.covered_a = covered_a;
  m.covered_b = covered_b;
  m.edge_tolerance_px = options.edge_tolerance_px;
  m.excluded_pixels = excluded_pixels;
  m.tolerant = tolerant.finish();
  m.classes = differenceClasses(a, b);
  if (a.width >= kSsimMinSide && a.height >= kSsimMinSide) {
    const double ssim = structuralSimilarity(a, b);
    if (std::isfinite(ssim)) m.ssim = ssim;
  }
  return m;
}

nlohmann::json Metrics::toJson() const {
  nlohmann::json j = all.toJson();
  j["width"] = width;
  j["height"] = height;
  j["identical"] = identical;
  j["covered_a"] = covered_a;
  j["covered_b"] = covered_b;
  j["edge_tolerance_px"] = edge_tolerance_px;
  j["excluded_pixels"] = excluded_pixels;
  j["ssim"] = ssim ? nlohmann::json(*ssim) : nlohmann::json(nullptr);
  j["tolerant"] = tolerant.toJson();
  j["classes"] = classes.toJson();
  return j;
}

}  // namespace phongdiff::compare
