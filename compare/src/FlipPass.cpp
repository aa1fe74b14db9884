#include "FlipPass.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "FlipConstants.hpp"
#include "FlipSrgb.hpp"
#include "phongdiff/core/ParallelBands.hpp"

namespace phongdiff::compare {

namespace {

int roundUp8(int n) {
  return (n + 7) / 8 * 8;
}

// A strip's ring of filtered rows should stay in a core's 1 MiB L2 cache beside its inputs.
constexpr std::uint64_t kRingBytes = 640 * 1024;
constexpr int kMinStrip = 64;
constexpr int kChunkRows = 256;

int ringSlots(const FlipFilters& f) {
  return 2 * f.maxRadius() + 1;
}

// Columns of a tile: as wide as the ring's budget allows, the image's width at most.
int stripFor(int width, const FlipFilters& f) {
  const std::uint64_t perColumn =
      static_cast<std::uint64_t>(ringSlots(f)) * 2 * kFlipPlanesPerImage * sizeof(float);
  const int fit = static_cast<int>(kRingBytes / perColumn) / 8 * 8;
  return std::min(roundUp8(width), std::max(kMinStrip, fit));
}

// The largest colour difference, that of green and blue, to the power kQc (in scalar float,
// as the reference computes it).
float maxColourDifference() {
  using namespace flipconst;
  const auto lab = [](float r, float g, float b) {
    float xyz[3];
    for (int i = 0; i < 3; ++i)
      xyz[i] = (kRgbToXyz[i][0] * r + kRgbToXyz[i][1] * g + kRgbToXyz[i][2] * b) * kInverseWhite[i];
    constexpr float kDelta = 6.0f / 29.0f;
    const auto f = [&](float t) {
      return t > kDelta * kDelta * kDelta ? std::pow(t, 1.0f / 3.0f)
                                          : 1.0f / (3.0f * kDelta * kDelta) * t + 4.0f / 29.0f;
    };
    const float fx = f(xyz[0]), fy = f(xyz[1]), fz = f(xyz[2]);
    const float l = 116.0f * fy - 16.0f;
    return std::array<float, 3>{l, 0.01f * l * (500.0f * (fx - fy)),
                                0.01f * l * (200.0f * (fy - fz))};
  };
  const auto green = lab(0.0f, 1.0f, 0.0f), blue = lab(0.0f, 0.0f, 1.0f);
  const float da = green[1] - blue[1], db = green[2] - blue[2];
  return std::pow(std::fabs(green[0] - blue[0]) + std::sqrt(da * da + db * db), kQc);
}

}  // namespace

// One thread's buffers, for tiles of at most `strip` columns: a decoded and a converted row of
// one image (the strip and pad columns on either side), the ring of filtered rows of both
// images, the tap pointers and the output row.
struct FlipPass::Worker {
  std::vector<float> rgb[3];
  std::vector<float> converted[4];  // Y, Cx, Cz, luminance
  std::vector<float> ring;
  std::vector<const float*> taps;
  std::vector<float> row;
  int slots = 0;
  int slotFloats = 0;

  Worker(int strip, int pad, int height) {
    const auto span = static_cast<std::size_t>(roundUp8(2 * pad + strip));
    for (auto& v : rgb) v.resize(span);
    for (auto& v : converted) v.resize(span);
    slots = std::min(2 * pad + 1, height);
    slotFloats = 2 * kFlipPlanesPerImage * strip;
    ring.resize(static_cast<std::size_t>(slots) * slotFloats);
    taps.resize(static_cast<std::size_t>(2 * pad + 1));
    row.resize(static_cast<std::size_t>(strip));
  }
  float* slot(int y) { return ring.data() + static_cast<std::size_t>(y % slots) * slotFloats; }
};

FlipPass::FlipPass(FlipSource reference, FlipSource test, const FlipFilters& filters, int threads,
                   const FlipKernels& kernels)
    : sources_{reference, test},
      filters_(filters),
      kernels_(kernels),
      width_(reference.image->width),
      height_(reference.image->height),
      pad_(filters.maxRadius()),
      strip_(stripFor(width_, filters)),
      cmax_(maxColourDifference()),
      pccmax_(flipconst::kPc * cmax_) {
  for (int y0 = 0; y0 < height_; y0 += kChunkRows)
    for (int x0 = 0; x0 < width_; x0 += strip_)
      tiles_.push_back({x0, std::min(width_, x0 + strip_), y0, std::min(height_, y0 + kChunkRows)});
  threads_ = core::bandThreads(static_cast<int>(tiles_.size()), threads);
  workers_.resize(static_cast<std::size_t>(threads_));
}

FlipPass::~FlipPass() = default;

std::uint64_t FlipPass::workingBytes(int width, const FlipFilters& filters) {
  const int strip = stripFor(width, filters);
  const auto span = static_cast<std::uint64_t>(roundUp8(2 * filters.maxRadius() + strip));
  const auto slots = static_cast<std::uint64_t>(ringSlots(filters));
  return sizeof(float) * (7 * span + slots * 2 * kFlipPlanesPerImage * strip + strip) +
         sizeof(float*) * slots;
}

int FlipPass::threadsFor(int width, int height, const FlipFilters& filters, int threads) {
  const int strip = stripFor(width, filters);
  const int tiles = ((height + kChunkRows - 1) / kChunkRows) * ((width + strip - 1) / strip);
  return core::bandThreads(tiles, threads);
}

void FlipPass::run(const FlipToning& toning, std::vector<float>& out, bool keepLarger) {
  core::forEachBand(
      static_cast<int>(tiles_.size()),
      [&](int tile, int worker) {
        auto& w = workers_[static_cast<std::size_t>(worker)];
        if (!w) w = std::make_unique<Worker>(strip_, pad_, height_);
        runTile(*w, tiles_[static_cast<std::size_t>(tile)], toning, out, keepLarger);
      },
      threads_);
}

namespace {

// Columns x0 - pad .. x0 + count - 1 + pad of row y as linear RGB into rgb[c][0 ..], columns
// outside the image repeating its first and last.
template <class Decode>
void decodeRowWith(const float* row, int width, int x0, int n, std::vector<float> (&rgb)[3],
                   Decode decode) {
  float* out[3] = {rgb[0].data(), rgb[1].data(), rgb[2].data()};
  for (int i = 0; i < n; ++i) {
    const float* px = row + 4 * std::clamp(x0 + i, 0, width - 1);
    for (int c = 0; c < 3; ++c) out[c][i] = decode(px[c]);
  }
}

void decodeRow(const FlipSource& s, int y, int x0, int pad, int count,
               std::vector<float> (&rgb)[3]) {
  const int width = s.image->width;
  const float* row = s.image->rgba.data() + static_cast<std::size_t>(y) * width * 4;
  const float* table = srgbTable();
  const int n = count + 2 * pad;
  switch (s.encoding) {
    case PixelEncoding::Linear:
      return decodeRowWith(row, width, x0 - pad, n, rgb, [](float v) { return v; });
    case PixelEncoding::Srgb8:
      return decodeRowWith(row, width, x0 - pad, n, rgb,
                           [table](float v) { return table[srgbSample8(v)]; });
    case PixelEncoding::Srgb16:
      return decodeRowWith(row, width, x0 - pad, n, rgb,
                           [table](float v) { return table[srgbSample16(v) >> 8]; });
  }
}

}  // namespace

void FlipPass::runTile(Worker& w, const Tile& t, const FlipToning& toning, std::vector<float>& out,
                       bool keepLarger) const {
  const FlipFilters& f = filters_;
  const int count = roundUp8(t.x1 - t.x0);  // output columns, whole lanes
  const int span = roundUp8(count + 2 * pad_);
  // Input row y into its slot: both images converted and filtered along the row.
  const auto filterRow = [&](int y) {
    float* slot = w.slot(y);
    for (int i = 0; i < 2; ++i) {
      decodeRow(sources_[i], y, t.x0, pad_, count, w.rgb);
      kernels_.convert({w.rgb[0].data(), w.rgb[1].data(), w.rgb[2].data(), span, toning.tone,
                        toning.scale, toning.curve, w.converted[0].data(), w.converted[1].data(),
                        w.converted[2].data(), w.converted[3].data()});
      const FlipHorizontalArgs h{w.converted[0].data(),
                                 w.converted[1].data(),
                                 w.converted[2].data(),
                                 w.converted[3].data(),
                                 pad_,
                                 count,
                                 f.spatialRadius,
                                 f.y.data(),
                                 f.cx.data(),
                                 f.cz1.data(),
                                 f.cz2.data(),
                                 f.featureRadius,
                                 f.gauss.data(),
                                 f.edge.data(),
                                 f.point.data(),
                                 slot,
                                 i};
      kernels_.horizontal(h);
    }
  };
  int next = std::max(0, t.y0 - pad_);  // the next input row to filter
  for (int y = t.y0; y < t.y1; ++y) {
    for (; next <= std::min(height_ - 1, y + pad_); ++next) filterRow(next);
    for (int j = 0; j <= 2 * pad_; ++j)
      w.taps[static_cast<std::size_t>(j)] = w.slot(std::clamp(y - pad_ + j, 0, height_ - 1));
    kernels_.vertical({w.taps.data(), pad_, count, f.spatialRadius, f.y.data(), f.cx.data(),
                       f.cz1.data(), f.cz2.data(), f.featureRadius, f.gauss.data(), f.edge.data(),
                       f.point.data(), cmax_, pccmax_, w.row.data()});
    float* dst = out.data() + static_cast<std::size_t>(y) * width_ + t.x0;
    const int n = t.x1 - t.x0;
    if (keepLarger) {
      for (int x = 0; x < n; ++x) dst[x] = std::max(dst[x], w.row[static_cast<std::size_t>(x)]);
    } else {
      std::copy(w.row.begin(), w.row.begin() + n, dst);
    }
  }
}

}  // namespace phongdiff::compare
