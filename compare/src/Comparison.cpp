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
  FigureAccumulator equalCovered;
  FigureAccumulator tolerant;
  long coveredA = 0, coveredB = 0, masked = 0, excluded = 0;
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
  const double threshold = w.options.overThreshold;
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
        s.signedError[c] = channelSignedError(pa[c], pb[c]);
        if (s.error[c] > s.max) {
          s.max = s.error[c];
          worst = c;
        }
      }
      const bool ca = covered(pa), cb = covered(pb);
      s.mismatch = ca != cb;
      s.nonFinite = !pixelFinite(pa) || !pixelFinite(pb);
      s.overThreshold = s.max > threshold;
      const bool otherTriangle = w.ids && w.a.primitive[i] != w.b.primitive[i];
      const PixelClass k = classify(ca, cb, otherTriangle, s.max);
      const bool masked = mask && mask[4 * i] > 0.5f;

      const float e = static_cast<float>(s.max);
      w.map.error[i] = e;
      // |signedError[worst]| is s.max (both in double, rounded alike): the sign is all it adds.
      std::uint8_t f = s.signedError[worst] < 0.0 ? ErrorMap::kNegative : 0;
      if (ca) f |= ErrorMap::kCoveredA;
      if (cb) f |= ErrorMap::kCoveredB;
      if (s.nonFinite) f |= ErrorMap::kNonFinite;
      if (k == PixelClass::Visibility) f |= ErrorMap::kVisibility;
      if (k == PixelClass::Quantization) f |= ErrorMap::kQuantization;
      if (masked) f |= ErrorMap::kMasked;
      w.map.flags[i] = f;

      if (masked) {
        ++sums.masked;
        continue;
      }
      sums.coveredA += ca;
      sums.coveredB += cb;
      histogram.add(e);
      // Most pixels of two renders are equal: they add nothing but their count.
      const bool plain = s.max == 0.0 && !s.nonFinite && !s.mismatch;
      FigureAccumulator& target =
          k == PixelClass::Equal && ca ? sums.equalCovered : sums.classes[static_cast<int>(k)];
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
  if (options.edgeTolerancePx < 0)
    throw core::InputError("edge tolerance: expected a pixel count >= 0, got " +
                           std::to_string(options.edgeTolerancePx));
  if (!std::isfinite(options.overThreshold) || options.overThreshold < 0.0)
    throw core::InputError("over-threshold: expected a finite error >= 0, got " +
                           std::to_string(options.overThreshold));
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
  const int px = options.edgeTolerancePx;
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
    total.equalCovered.merge(s.equalCovered);
    total.tolerant.merge(s.tolerant);
    total.coveredA += s.coveredA;
    total.coveredB += s.coveredB;
    total.masked += s.masked;
    total.excluded += s.excluded;
  }
  const auto classSum = [&](PixelClass k) -> const FigureAccumulator& {
    return total.classes[static_cast<int>(k)];
  };
  FigureAccumulator equal = classSum(PixelClass::Equal);
  equal.merge(total.equalCovered);
  FigureAccumulator all;
  for (int k = 0; k < kPixelClassCount; ++k)
    all.merge(k == static_cast<int>(PixelClass::Equal) ? equal : total.classes[k]);
  FigureAccumulator coveredBoth = classSum(PixelClass::Visibility);
  coveredBoth.merge(classSum(PixelClass::Shading));
  coveredBoth.merge(classSum(PixelClass::Quantization));
  coveredBoth.merge(total.equalCovered);
  // Without ids the same triangle is not known: no pixel is counted as such.
  FigureAccumulator sameTriangle;
  if (map.ids) {
    sameTriangle.merge(classSum(PixelClass::Shading));
    sameTriangle.merge(classSum(PixelClass::Quantization));
    sameTriangle.merge(total.equalCovered);
  }

  Metrics& m = result.metrics;
  m.width = a.width;
  m.height = a.height;
  m.all = all.finish();
  m.identical = m.all.mse == 0.0 && m.all.coverageMismatch == 0 && m.all.nonFinite == 0;
  m.coveredA = total.coveredA;
  m.coveredB = total.coveredB;
  m.maskedPixels = total.masked;
  m.edgeTolerancePx = px;
  m.excludedPixels = total.excluded;
  m.overThreshold = options.overThreshold;
  m.tolerant = px > 0 ? total.tolerant.finish() : m.all;
  DifferenceClasses& d = m.classes;
  d.ids = map.ids;
  d.coverage = classSum(PixelClass::Coverage).finish();
  d.visibility = classSum(PixelClass::Visibility).finish();
  d.shading = classSum(PixelClass::Shading).finish();
  d.quantization = classSum(PixelClass::Quantization).finish();
  d.background = classSum(PixelClass::Background).finish();
  d.equal = equal.finish();
  d.sameTriangle = sameTriangle.finish();
  d.coveredBoth = coveredBoth.finish();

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
