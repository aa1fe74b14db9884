#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/core/TextFormat.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "AntiAliasing.hpp"
#include "ErrorHistogram.hpp"
#include "FigureAccumulator.hpp"
#include "FlipFilters.hpp"
#include "FlipPooling.hpp"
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
  long antiAliased = 0;  // over the threshold but anti-aliased (CompareOptions::ignoreAa)
};

// The two images' samples: float RGBA, or RGBA bytes read as float(v / 255.0)
// (ByteImage.hpp), the floats toImage() would hold.
struct Walk {
  const float* floatsA;
  const float* floatsB;
  const std::uint8_t* bytesA;
  const std::uint8_t* bytesB;
  const std::int32_t* idsA;  // nullptr without ids
  const std::int32_t* idsB;
  int width;
  int height;
  const CompareOptions& options;
  bool ids;
  const std::vector<std::uint8_t>& excluded;  // empty when the edge tolerance is off
  ErrorMap& map;
};

struct ByteFloats {
  float v[256];
  ByteFloats() {
    for (int k = 0; k < 256; ++k) v[k] = static_cast<float>(k / 255.0);
  }
};

template <bool kBytes>
bool antiAliasedAt(const Walk& w, const float* value, int x, int y) {
  if constexpr (kBytes)
    return antiAliasedInEither(BytePixels{w.bytesA, w.width, w.height, value},
                               BytePixels{w.bytesB, w.width, w.height, value}, x, y);
  else
    return antiAliasedInEither(FloatPixels{w.floatsA, w.width, w.height},
                               FloatPixels{w.floatsB, w.width, w.height}, x, y);
}

template <bool kBytes>
void walkBand(const Walk& w, int band, BandSums& sums, ErrorHistogram& histogram) {
  static const ByteFloats kTable;
  const int width = w.width;
  const int y0 = band * kBandRows;
  const int y1 = std::min(w.height, y0 + kBandRows);
  const float* mask = w.options.mask ? w.options.mask->rgba.data() : nullptr;
  const double threshold = w.options.overThreshold;
  for (int y = y0; y < y1; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * width + x;
      float la[4], lb[4];
      const float* pa = la;
      const float* pb = lb;
      if constexpr (kBytes) {
        // Equal bytes: what the steps below give an equal pixel, without them (most pixels
        // of two screenshots). Bytes are never masked here: the mask is a float image.
        if (!mask && std::memcmp(w.bytesA + 4 * i, w.bytesB + 4 * i, 4) == 0) {
          const bool both = kTable.v[w.bytesA[4 * i + 3]] > 0.5f;
          w.map.error[i] = 0.0f;
          w.map.flags[i] = both ? ErrorMap::kCoveredA | ErrorMap::kCoveredB : 0;
          sums.coveredA += both;
          sums.coveredB += both;
          histogram.add(0.0f);
          (both ? sums.equalCovered : sums.classes[static_cast<int>(PixelClass::Equal)]).addEqual();
          continue;
        }
        for (int c = 0; c < 4; ++c) {
          la[c] = kTable.v[w.bytesA[4 * i + c]];
          lb[c] = kTable.v[w.bytesB[4 * i + c]];
        }
      } else {
        pa = w.floatsA + 4 * i;
        pb = w.floatsB + 4 * i;
      }
      PixelSample s;
      s.max = 0.0;
      int worst = 0;
      for (int c = 0; c < 3; ++c) {
        if constexpr (kBytes) {  // finite: channelError's and channelSignedError's values
          s.signedError[c] = static_cast<double>(pa[c]) - static_cast<double>(pb[c]);
          s.error[c] = std::fabs(s.signedError[c]);
        } else {
          s.error[c] = channelError(pa[c], pb[c]);
          s.signedError[c] = channelSignedError(pa[c], pb[c]);
        }
        if (s.error[c] > s.max) {
          s.max = s.error[c];
          worst = c;
        }
      }
      const bool ca = covered(pa), cb = covered(pb);
      s.mismatch = ca != cb;
      s.nonFinite = !kBytes && (!pixelFinite(pa) || !pixelFinite(pb));
      s.overThreshold = s.max > threshold;
      const bool otherTriangle = w.ids && w.idsA[i] != w.idsB[i];
      const PixelClass k = classify(ca, cb, otherTriangle, s.max);
      const bool masked = mask && mask[4 * i] > 0.5f;
      const bool aa = w.options.ignoreAa && s.overThreshold && !s.nonFinite &&
                      antiAliasedAt<kBytes>(w, kTable.v, x, y);
      if (aa) s.overThreshold = false;  // counted apart, drawn in its own colour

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
      if (aa) f |= ErrorMap::kAntiAliased;
      w.map.flags[i] = f;

      if (masked) {
        ++sums.masked;
        continue;
      }
      sums.antiAliased += aa;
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

template <typename Image>
void validate(const Image& a, const Image& b, const CompareOptions& options) {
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
  if (options.flip) (void)flipFilters(options.flip->options.ppd);  // a bad ppd before the work
}

// ꟻLIP of the pair, the reference as the request says, pooled over the unmasked pixels.
void addFlip(const core::Image& a, const core::Image& b, const CompareOptions& options,
             Comparison& result) {
  const FlipRequest& r = *options.flip;
  const FlipImage fa{a, r.encodingA, r.labelA}, fb{b, r.encodingB, r.labelB};
  const bool referenceIsB = r.reference == FlipReference::B;
  FlipResult f = flip(referenceIsB ? fb : fa, referenceIsB ? fa : fb, r.options);
  if (options.mask != nullptr) poolFlipMap(f.map, f.figures, options.mask);
  result.metrics.flip = f.figures;
  result.flip = std::move(f.map);
}

// The one pass and every figure but SSIM, which the caller adds, into `result` (whose error
// map is walk.map).
void walkInto(const Walk& walk, bool bytes, Comparison& result) {
  const CompareOptions& options = walk.options;
  const int px = options.edgeTolerancePx;
  ErrorMap& map = result.errors;
  map.width = walk.width;
  map.height = walk.height;
  map.ids = walk.ids;
  map.signs = true;
  const std::size_t n = static_cast<std::size_t>(walk.width) * walk.height;
  resizeWithHugePages(map.error, n);
  resizeWithHugePages(map.flags, n);

  const int bands = (walk.height + kBandRows - 1) / kBandRows;
  const int threads = core::bandThreads(bands, options.threads);
  std::vector<BandSums> sums(static_cast<std::size_t>(bands));
  std::vector<ErrorHistogram> histograms(static_cast<std::size_t>(threads));
  core::forEachBand(
      bands,
      [&](int band, int worker) {
        BandSums& s = sums[static_cast<std::size_t>(band)];
        ErrorHistogram& h = histograms[static_cast<std::size_t>(worker)];
        bytes ? walkBand<true>(walk, band, s, h) : walkBand<false>(walk, band, s, h);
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
    total.antiAliased += s.antiAliased;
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
  m.width = walk.width;
  m.height = walk.height;
  m.all = all.finish();
  m.identical = m.all.mse == 0.0 && m.all.coverageMismatch == 0 && m.all.nonFinite == 0;
  m.coveredA = total.coveredA;
  m.coveredB = total.coveredB;
  m.maskedPixels = total.masked;
  m.edgeTolerancePx = px;
  m.excludedPixels = total.excluded;
  m.overThreshold = options.overThreshold;
  m.ignoreAa = options.ignoreAa;
  m.antiAliasedPixels = total.antiAliased;
  map.antiAliasing = options.ignoreAa;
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
}

template <typename Image>
void addSsim(const Image& a, const Image& b, const CompareOptions& options, Metrics& m) {
  if (options.ssim && a.width >= kSsimMinSide && a.height >= kSsimMinSide) {
    const double ssim =
        structuralSimilarity(a, b, {.threads = options.threads, .mask = options.mask});
    if (std::isfinite(ssim)) m.ssim = ssim;
  }
}

}  // namespace

Comparison compare(const core::Image& a, const core::Image& b, const CompareOptions& options) {
  validate(a, b, options);
  const int px = options.edgeTolerancePx;
  const std::vector<std::uint8_t> excluded =
      px > 0 ? edgeExclusionMask(a, b, px) : std::vector<std::uint8_t>{};
  const bool ids = hasTriangleIds(a, b);
  Comparison result;
  const Walk w{a.rgba.data(),
               b.rgba.data(),
               nullptr,
               nullptr,
               ids ? a.primitive.data() : nullptr,
               ids ? b.primitive.data() : nullptr,
               a.width,
               a.height,
               options,
               ids,
               excluded,
               result.errors};
  walkInto(w, false, result);
  addSsim(a, b, options, result.metrics);
  if (options.flip) addFlip(a, b, options, result);
  return result;
}

Comparison compare(const ByteImage& a, const ByteImage& b, const CompareOptions& options) {
  validate(a, b, options);
  // The edge mask is made from float images; the tolerance is rare on screenshots.
  if (options.edgeTolerancePx > 0) return compare(toImage(a), toImage(b), options);
  Comparison result;
  const std::vector<std::uint8_t> none;
  const Walk w{nullptr, nullptr,  a.rgba.data(), b.rgba.data(), nullptr, nullptr,
               a.width, a.height, options,       false,         none,    result.errors};
  walkInto(w, true, result);
  addSsim(a, b, options, result.metrics);
  if (options.flip) addFlip(toImage(a), toImage(b), options, result);
  return result;
}

}  // namespace phongdiff::compare
