#include "phongdiff/compare/Flip.hpp"

#include <cmath>
#include <string>

#include "FlipExposureRange.hpp"
#include "FlipFilters.hpp"
#include "FlipPass.hpp"
#include "FlipPooling.hpp"
#include "HugePages.hpp"
#include "PixelError.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/core/ParallelBands.hpp"
#include "phongdiff/core/TextFormat.hpp"

namespace phongdiff::compare {

namespace {

// ꟻLIP has no value for NaN or infinity (the reference's exposure range and filters would
// spread them): say where the first one is.
void requireFinite(const FlipImage& f, const char* role) {
  const core::Image& image = f.image;
  long bad = 0;
  std::size_t first = 0;
  const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
  for (std::size_t i = 0; i < n; ++i) {
    const float* p = image.rgba.data() + 4 * i;
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) continue;
    if (bad++ == 0) first = i;
  }
  if (bad == 0) return;
  const std::string label = f.label.empty() ? std::string("the ") + role + " image" : f.label;
  throw core::InputError(core::formatText(
      "%s: %ld non-finite pixel%s (the first at x %zu, y %zu); ꟻLIP needs finite values",
      label.c_str(), bad, bad == 1 ? "" : "s", first % static_cast<std::size_t>(image.width),
      first / static_cast<std::size_t>(image.width)));
}

FlipToning toningFor(ToneMapper mapper, float exposure) {
  FlipToning t;
  t.tone = mapper == ToneMapper::Reinhard ? FlipTone::Reinhard : FlipTone::Curve;
  t.scale = std::pow(2.0f, exposure);
  t.curve = toneCurve(mapper);
  return t;
}

}  // namespace

// The map, the luminance copy of the exposure range or the pooling's three sorting arrays
// (16 bytes a pixel), and each thread's rows and ring.
std::uint64_t flipNeed(int width, int height, float ppd, int threads) {
  if (!std::isfinite(ppd) || ppd < kMinPixelsPerDegree || ppd > kMaxPixelsPerDegree) return 0;
  const FlipFilters filters = flipFilters(ppd);
  using core::MemoryBudget;
  return MemoryBudget::product(static_cast<std::uint64_t>(width),
                               static_cast<std::uint64_t>(height), 16) +
         MemoryBudget::product(
             FlipPass::workingBytes(width, filters),
             static_cast<std::uint64_t>(FlipPass::threadsFor(width, height, filters, threads)));
}

FlipMode flipModeFor(PixelEncoding reference, PixelEncoding test, const FlipOptions& options) {
  if (options.mode) return *options.mode;
  return reference == PixelEncoding::Linear || test == PixelEncoding::Linear ? FlipMode::Hdr
                                                                             : FlipMode::Ldr;
}

FlipResult flip(const FlipImage& reference, const FlipImage& test, const FlipOptions& options) {
  requireSameSize(reference.image, test.image);
  if (reference.image.width == 0 || reference.image.height == 0)
    throw core::InputError("ꟻLIP: the images are empty (0 pixels)");
  const FlipFilters filters = flipFilters(options.ppd);
  requireFinite(reference, "reference");
  requireFinite(test, "test");
  const int width = reference.image.width, height = reference.image.height;
  core::MemoryBudget::require(flipNeed(width, height, options.ppd, options.threads),
                              "ꟻLIP of two " + core::sizeText(width, height) + " images");

  FlipResult result;
  FlipFigures& f = result.figures;
  f.mode = flipModeFor(reference.encoding, test.encoding, options);
  f.ppd = options.ppd;
  f.toneMapper = options.toneMapper;
  FlipMap& map = result.map;
  map.width = width;
  map.height = height;
  resizeWithHugePages(map.values, static_cast<std::size_t>(width) * height);  // zeros

  const FlipSource ref{&reference.image, reference.encoding}, tst{&test.image, test.encoding};
  FlipPass pass(ref, tst, filters, options.threads);
  if (f.mode == FlipMode::Ldr) {
    pass.run({}, map.values, false);
  } else {
    const FlipExposures e = flipExposures(ref, options.toneMapper);
    f.exposures = e;
    const float step = e.count > 1 ? (e.stop - e.start) / static_cast<float>(e.count - 1) : 0.0f;
    for (int i = 0; i < e.count; ++i)
      pass.run(toningFor(options.toneMapper, e.start + static_cast<float>(i) * step), map.values,
               i > 0);
  }
  poolFlipMap(map, f);
  return result;
}

}  // namespace phongdiff::compare
