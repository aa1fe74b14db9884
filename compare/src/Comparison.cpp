#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/core/TextFormat.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "ErrorHistogram.hpp"
#include "FigureAccumulator.hpp"
#include "HugePages.hpp"
#include "PixelError.hpp"
#include "phongdiff/compare/EdgeMask.hpp"
#include "phongdiff/compare/StructuralSimilarity.hpp"
#include "phongdiff/core/ParallelBands.hpp"

namespace phongdiff::compare {

namespace {

// Bands of a fixed height, whatever the thread count: each band's sums are taken in
// row-major order and the bands merged in order, so every figure is the same, bit for bit,
// for every thread count.
constexpr int kBandRows = 16;

// The sums of one band. The equal pixels are split by coverage, so that the covered ones
// join same_triangle and covered_both.
struct BandSums {
  FigureAccumulator classes[kPixelClassCount];
  FigureAccumulator equal_covered;
  FigureAccumulator tolerant;
  long covered_a = 0, covered_b = 0, masked = 0, excluded = 0;
};

struct Walk {
  const core::Image& a;
  const core::Image& b;
  const CompareOptions& options;
  bool ids;
  const std::vector<std::uint8_t>& excluded;  // empty when the edge tolerance is off
  ErrorMap& map;
};

void walkBand(const Walk& w, int band, BandSums& sums, ErrorHistogram& histogram) {
  const int width = w.a.width;
  const int y0 = band * kBandRows;
  const int y1 = std::min(w.a.height, y0 + kBandRows);
  const float* mask = w.options.mask ? w.options.mask->rgba.data() : nullptr;
  const double threshold = w.options.over_threshold;
  for (int y = y0; y < y1; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * width + x;
      const float* pa = w.a.rgba.data() + 4 * i;
      const float* pb = w.b.rgba.data() + 4 * i;
      PixelSample s;
      s.max = 0.0;
      int worst = 0;
      for (int c = 0; c < 3; ++c) {
        s.error[c] = channelError(pa[c], pb[c]);
        s.signed_[c] = channelSignedError(pa[c], pb[c]);
        if (s.error[c] > s.max) {
          s.max = s.error[c];
          worst = c;
        }
      }
      const bool ca = covered(pa), cb = covered(pb);
      s.mismatch = ca != cb;
      s.non_finite = !pixelFinite(pa) || !pixelFinite(pb);
      s.over_threshold = s.max > threshold;
      const bool other_triangle = w.ids && w.a.primitive[i] != w.b.primitive[i];
      const PixelClass k = classify(ca, cb, other_triangle, s.max);
      const bool masked = mask && mask[4 * i] > 0.5f;

      const float e = static_cast<float>(s.max);
      w.map.error[i] = e;
      // |signed_[worst]| is s.max (both in double, rounded alike): the sign is all it adds.
      std::uint8_t f = s.signed_[worst] < 0.0 ? ErrorMap::kNegative : 0;
      if (ca) f |= ErrorMap::kCoveredA;
      if (cb) f |= ErrorMap::kCoveredB;
      if (s.non_finite) f |= ErrorMap::kNonFinite;
      if (k == PixelClass::kVisibility) f |= ErrorMap::kVisibility;
      if (k == PixelClass::kQuantization) f |= ErrorMap::kQuantization;
      if (masked) f |= ErrorMap::kMasked;
      w.map.flags[i] = f;

      if (masked) {
        ++sums.masked;
        continue;
      }
      sums.covered_a += ca;
      sums.covered_b += cb;
      histogram.add(e);
      // Most pixels of two renders are equal: they add nothing but their count.
      const bool plain = s.max == 0.0 && !s.non_finite && !s.mismatch;
      FigureAccumulator& target =
          k == PixelClass::kEqual && ca ? sums.equal_covered : sums.classes[static_cast<int>(k)];
      plain ? target.addEqual() : target.add(x, y, s);
      if (!w.excluded.empty()) {
        if (w.excluded[i])
          ++sums.excluded;
        else
          plain ? sums.tolerant.addEqual() : sums.tolerant.add(x, y, s);
      }
    }
  }
}

void validate(const core::Image& a, const core::Image& b, const CompareOptions& options) {
  requireSameSize(a, b);
  if (options.edge_tolerance_px < 0)
    throw core::InputError("edge tolerance: expected a pixel count >= 0, got " +
                           std::to_string(options.edge_tolerance_px));
  if (!std::isfinite(options.over_threshold) || options.over_threshold < 0.0)
    throw core::InputError("over-threshold: expected a finite error >= 0, got " +
                           std::to_string(options.over_threshold));
  if (const core::Image* m = options.mask) {
    if (m->width < 0 || m->height < 0 ||
        m->rgba.size() != static_cast<std::size_t>(m->width) * m->height * 4)
      throw std::invalid_argument("mask: rgba size does not match width x height x 4");
    if (m->width != a.width || m->height != a.height)
      throw core::InputError("mask size differs: " + core::sizeText(m->width, m->height) +
                             " vs the images' " + core::sizeText(a.width, a.height));
  }
}

}  // namespace

Comparison compare(const core::Image& a, const core::Image& b, const CompareOptions& options) {
  validate(a, b, options);
  const int px = options.edge_tolerance_px;
  const std::vector<std::uint8_t> excluded =
      px > 0 ? edgeExclusionMask(a, b, px) : std::vector<std::uint8_t>{};

  Comparison result;
  ErrorMap& map = result.errors;
  map.width = a.width;
  map.height = a.height;
  map.ids = hasTriangleIds(a, b);
  map.signs = true;
  const std::size_t n = static_cast<std::size_t>(a.width) * a.height;
  resizeWithHugePages(map.error, n);
  resizeWithHugePages(map.flags, n);

  const int bands = (a.height + kBandRows - 1) / kBandRows;
  const int threads = core::bandThreads(bands, options.threads);
  std::vector<BandSums> sums(static_cast<std::size_t>(bands));
  std::vector<ErrorHistogram> histograms(static_cast<std::size_t>(threads));
  const Walk walk{a, b, options, map.ids, excluded, map};
  core::forEachBand(
      bands,
      [&](int band, int worker) {
        walkBand(walk, band, sums[static_cast<std::size_t>(band)],
                 histograms[static_cast<std::size_t>(worker)]);
      },
      threads);

  // Bands in order, then classes in order: a fixed order of every floating-point sum.
  BandSums total;
  for (const BandSums& s : sums) {
    for (int k = 0; k < kPixelClassCount; ++k) total.classes[k].merge(s.classes[k]);
    total.equal_covered.merge(s.equal_covered);
    total.tolerant.merge(s.tolerant);
    total.covered_a += s.covered_a;
    total.covered_b += s.covered_b;
    total.masked += s.masked;
    total.excluded += s.excluded;
  }
  const auto classSum = [&](PixelClass k) -> const FigureAccumulator& {
    return total.classes[static_cast<int>(k)];
  };
  FigureAccumulator equal = classSum(PixelClass::kEqual);
  equal.merge(total.equal_covered);
  FigureAccumulator all;
  for (int k = 0; k < kPixelClassCount; ++k)
    all.merge(k == static_cast<int>(PixelClass::kEqual) ? equal : total.classes[k]);
  FigureAccumulator covered_both = classSum(PixelClass::kVisibility);
  covered_both.merge(classSum(PixelClass::kShading));
  covered_both.merge(classSum(PixelClass::kQuantization));
  covered_both.merge(total.equal_covered);
  // Without ids the same triangle is not known: no pixel is counted as such.
  FigureAccumulator same_triangle;
  if (map.ids) {
    same_triangle.merge(classSum(PixelClass::kShading));
    same_triangle.merge(classSum(PixelClass::kQuantization));
    same_triangle.merge(total.equal_covered);
  }

  Metrics& m = result.metrics;
  m.width = a.width;
  m.height = a.height;
  m.all = all.finish();
  m.identical = m.all.mse == 0.0 && m.all.coverage_mismatch == 0 && m.all.non_finite == 0;
  m.covered_a = total.covered_a;
  m.covered_b = total.covered_b;
  m.masked_pixels = total.masked;
  m.edge_tolerance_px = px;
  m.excluded_pixels = total.excluded;
  m.over_threshold = options.over_threshold;
  m.tolerant = px > 0 ? total.tolerant.finish() : m.all;
  DifferenceClasses& d = m.classes;
  d.ids = map.ids;
  d.coverage = classSum(PixelClass::kCoverage).finish();
  d.visibility = classSum(PixelClass::kVisibility).finish();
  d.shading = classSum(PixelClass::kShading).finish();
  d.quantization = classSum(PixelClass::kQuantization).finish();
  d.background = classSum(PixelClass::kBackground).finish();
  d.equal = equal.finish();
  d.same_triangle = same_triangle.finish();
  d.covered_both = covered_both.finish();

  if (m.all.pixels > 0) {
    for (std::size_t t = 1; t < histograms.size(); ++t) histograms[0].merge(histograms[t]);
    m.percentiles = histograms[0].percentiles(m.all.pixels, map);
  }
  if (options.ssim && a.width >= kSsimMinSide && a.height >= kSsimMinSide) {
    const double ssim =
        structuralSimilarity(a, b, {.threads = options.threads, .mask = options.mask});
    if (std::isfinite(ssim)) m.ssim = ssim;
  }
  return result;
}

}  // namespace phongdiff::compare
