#include "phongdiff/compare/StructuralSimilarity.hpp"
#include "phongdiff/core/TextFormat.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <thread>

#include "PixelError.hpp"
#include "phongdiff/core/ParallelBands.hpp"

namespace phongdiff::compare {
namespace {

constexpr int kRadius = 5;  // int(3.5 * 1.5 + 0.5): scikit-image's truncate of 3.5 sigma
constexpr int kTaps = 2 * kRadius + 1;
constexpr double kSigma = 1.5;
constexpr double kC1 = 0.01 * 0.01;  // (K1 * data_range)^2
constexpr double kC2 = 0.03 * 0.03;  // (K2 * data_range)^2

// The five filtered quantities: a, b, a*a, b*b, a*b.
constexpr int kFields = 5;

// AVX2 where the CPU has it, chosen at load time (same IEEE operations in the same order, so
// the same result as the baseline SSE2 code: no FMA).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(__SANITIZE_ADDRESS__)
#define PHONGDIFF_SSIM_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define PHONGDIFF_SSIM_CLONES
#endif

struct Weights {
  double w[kTaps];
};

Weights gaussianWeights() {
  Weights g{};
  double sum = 0.0;
  for (int k = 0; k < kTaps; ++k) {
    const double x = k - kRadius;
    g.w[k] = std::exp(-0.5 * x * x / (kSigma * kSigma));
    sum += g.w[k];
  }
  for (double& w : g.w) w /= sum;
  return g;
}

// Mirror about the edge (d c b a | a b c d): one reflection suffices since n >= kTaps.
int reflect(int i, int n) {
  if (i < 0) return -i - 1;
  if (i >= n) return 2 * n - 1 - i;
  return i;
}

// Symmetric 11-tap filter of one row of `in` (padded by kRadius on both sides) into `out`.
// Double throughout: the variances are differences of nearly equal second moments, and
// float would leave errors of 1e-7 against C2 = 9e-4, i.e. up to 1e-4 in S.
PHONGDIFF_SSIM_CLONES void filterRow(const double* in, double* out, int n, const Weights& g) {
  for (int x = 0; x < n; ++x) {
    const double* p = in + x;
    double s = g.w[kRadius] * p[kRadius];
    for (int k = 0; k < kRadius; ++k) s += g.w[k] * (p[k] + p[kTaps - 1 - k]);
    out[x] = s;
  }
}

// The column filter of one output row: out[i] = sum_k w[k] rows[k][i], for the kFields rows
// of a slot at once (they are contiguous). All taps of a pixel in registers, summed in the
// same order as in filterRow (tap by tap over the row, it was three loads and a store per
// tap and pixel).
PHONGDIFF_SSIM_CLONES void filterColumns(const double* const* rows, double* __restrict out, int n,
                                         const Weights& g) {
  const double* __restrict r[kTaps];
  for (int k = 0; k < kTaps; ++k) r[k] = rows[k];
  for (int x = 0; x < n; ++x) {
    double s = g.w[kRadius] * r[kRadius][x];
    for (int k = 0; k < kRadius; ++k) s += g.w[k] * (r[k][x] + r[kTaps - 1 - k][x]);
    out[x] = s;
  }
}

// S of each pixel of one strip row from its filtered moments (kFields rows of n: a, b, a*a,
// b*b, a*b). No branch, so the compiler vectorises it; the divisions are most of its cost.
PHONGDIFF_SSIM_CLONES void structureRow(const double* moments, int n, double* ssim) {
  const double* ma = moments;
  const double* mb = ma + n;
  const double* maa = mb + n;
  const double* mbb = maa + n;
  const double* mab = mbb + n;
  for (int i = 0; i < n; ++i) {
    const double va = maa[i] - ma[i] * ma[i];
    const double vb = mbb[i] - mb[i] * mb[i];
    const double cov = mab[i] - ma[i] * mb[i];
    ssim[i] = ((2.0 * ma[i] * mb[i] + kC1) * (2.0 * cov + kC2)) /
              ((ma[i] * ma[i] + mb[i] * mb[i] + kC1) * (va + vb + kC2));
  }
}

// The five fields of one channel of a source row (n pixels from RGBA floats) into
// fields[0 .. 5n): a, b, a*a, b*b, a*b, each a row of n.
PHONGDIFF_SSIM_CLONES void loadFields(const float* __restrict ra, const float* __restrict rb, int n,
                                      double* __restrict fields) {
  double* pa = fields;
  double* pb = pa + n;
  double* paa = pb + n;
  double* pbb = paa + n;
  double* pab = pbb + n;
  for (int i = 0; i < n; ++i) {
    const double va = ra[4 * i];
    const double vb = rb[4 * i];
    pa[i] = va;
    pb[i] = vb;
    paa[i] = va * va;
    pbb[i] = vb * vb;
    pab[i] = va * vb;
  }
}

// The same from RGBA bytes, each read as float(v / 255.0) (ByteImage.hpp).
PHONGDIFF_SSIM_CLONES void loadByteFields(const std::uint8_t* __restrict ra,
                                          const std::uint8_t* __restrict rb, int n,
                                          double* __restrict fields) {
  static const float* const kValue = [] {
    static float v[256];
    for (int k = 0; k < 256; ++k) v[k] = static_cast<float>(k / 255.0);
    return v;
  }();
  double* pa = fields;
  double* pb = pa + n;
  double* paa = pb + n;
  double* pbb = paa + n;
  double* pab = pbb + n;
  for (int i = 0; i < n; ++i) {
    const double va = kValue[ra[4 * i]];
    const double vb = kValue[rb[4 * i]];
    pa[i] = va;
    pb[i] = vb;
    paa[i] = va * va;
    pbb[i] = vb * vb;
    pab[i] = va * vb;
  }
}

// Columns are filtered in strips of this width, so that the ring of one strip (kTaps slots x
// kFields rows, 230 KB) stays in the core's cache: over the whole width (1.8 MB at 4096
// pixels) the column filter waited on memory. Every output is the same sum in the same order.
constexpr int kStripWidth = 64;

// Buffers of one thread, allocated before the threads start so that they cannot throw.
struct Workspace {
  std::vector<double> padded;   // kFields rows of strip width + 2 kRadius
  std::vector<double> ring;     // kTaps slots x kFields rows of strip width: row-filtered rows
  std::vector<double> moments;  // kFields rows of strip width: fully filtered, one output row
  std::vector<double> ssim;     // strip width: S of one output row
};

// One image's RGBA samples: floats, or bytes read as float(v / 255.0) (ByteImage.hpp), which
// are the floats the float image of the same file holds: the same sums either way.
struct Source {
  const float* floats = nullptr;
  const std::uint8_t* bytes = nullptr;
  int width = 0;
  int height = 0;
  float at(int x, int y, int c) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4 + c;
    return floats ? floats[i] : byteValue(bytes[i]);
  }
  static float byteValue(std::uint8_t v) {
    static const ByteFloats kTable;
    return kTable.v[v];
  }
  struct ByteFloats {
    float v[256];
    ByteFloats() {
      for (int k = 0; k < 256; ++k) v[k] = static_cast<float>(k / 255.0);
    }
  };
};

struct Job {
  Source a;
  Source b;
  Weights g;
  std::vector<double>* rowSums;  // [channel][y]: sum of S over the cropped columns of row y
  std::vector<long>* rowCounts;  // [y]: the pixels of row y in those sums
  float* map;                    // nullptr, or width x height
  const core::Image* mask;       // nullptr, or pixels with R > 0.5 left out of the sums
};

// Columns [x0, x0 + n) of one strip.
struct Strip {
  int x0;
  int n;
};

// Row-filters columns `s` of source row `y` of channel `c` into ring slot `slot`.
void filterSourceRow(const Job& job, Workspace& ws, const Strip& s, int c, int y, int slot) {
  const int w = job.a.width;
  const int paddedW = s.n + 2 * kRadius;
  double* pa = ws.padded.data();
  double* pb = pa + paddedW;
  double* paa = pb + paddedW;
  double* pbb = paa + paddedW;
  double* pab = pbb + paddedW;
  const int first = s.x0 - kRadius;
  if (first >= 0 && first + paddedW <= w) {  // inside the image: no reflection
    const std::size_t at = (static_cast<std::size_t>(y) * w + first) * 4 + c;
    if (job.a.floats && job.b.floats)
      loadFields(job.a.floats + at, job.b.floats + at, paddedW, pa);
    else
      loadByteFields(job.a.bytes + at, job.b.bytes + at, paddedW, pa);
  } else {
    for (int i = 0; i < paddedW; ++i) {
      const int x = reflect(first + i, w);
      const double va = job.a.at(x, y, c);
      const double vb = job.b.at(x, y, c);
      pa[i] = va;
      pb[i] = vb;
      paa[i] = va * va;
      pbb[i] = vb * vb;
      pab[i] = va * vb;
    }
  }
  double* out = ws.ring.data() + static_cast<std::size_t>(slot) * kFields * s.n;
  for (int f = 0; f < kFields; ++f)
    filterRow(ws.padded.data() + static_cast<std::size_t>(f) * paddedW,
              out + static_cast<std::size_t>(f) * s.n, s.n, job.g);
}

// Output rows [y0, y1) of columns `s` of every channel: each keeps the kTaps row-filtered
// source rows around it in a ring, so a band costs 2 kRadius extra row filters, not a
// full-size intermediate. The strips of a row are taken left to right and each row's sum
// carried from one to the next: the same additions in the same order as over the whole row.
void runStrip(const Job& job, Workspace& ws, const Strip& s, int y0, int y1) {
  const int w = job.a.width;
  const int h = job.a.height;
  const int n = s.n;
  const auto slotOf = [](int j) { return ((j % kTaps) + kTaps) % kTaps; };
  for (int c = 0; c < 3; ++c) {
    for (int j = y0 - kRadius; j < y0 + kRadius; ++j)
      filterSourceRow(job, ws, s, c, reflect(j, h), slotOf(j));
    for (int y = y0; y < y1; ++y) {
      const int j = y + kRadius;
      filterSourceRow(job, ws, s, c, reflect(j, h), slotOf(j));
      const double* rows[kTaps];
      for (int k = 0; k < kTaps; ++k)
        rows[k] = ws.ring.data() + static_cast<std::size_t>(slotOf(y - kRadius + k)) * kFields * n;
      filterColumns(rows, ws.moments.data(), kFields * n, job.g);
      const double* ma = ws.moments.data();
      const bool croppedRow = y >= kRadius && y < h - kRadius;
      double rowSum = job.rowSums[c][static_cast<std::size_t>(y)];
      long rowCount = (*job.rowCounts)[static_cast<std::size_t>(y)];
      float* mapRow = job.map ? job.map + static_cast<std::size_t>(y) * w + s.x0 : nullptr;
      const float* maskRow =
          job.mask ? job.mask->rgba.data() + (static_cast<std::size_t>(y) * w + s.x0) * 4 : nullptr;
      double* ssim = ws.ssim.data();
      structureRow(ma, n, ssim);
      // Summed in column order, as one pixel at a time would: the same result.
      if (croppedRow) {
        const int i0 = std::max(0, kRadius - s.x0);
        const int i1 = std::min(n, w - kRadius - s.x0);
        for (int i = i0; i < i1; ++i) {
          if (maskRow && maskRow[4 * i] > 0.5f) continue;
          rowSum += ssim[i];
          if (c == 0) ++rowCount;
        }
      }
      if (mapRow)
        for (int i = 0; i < n; ++i) mapRow[i] += static_cast<float>(ssim[i] / 3.0);
      job.rowSums[c][static_cast<std::size_t>(y)] = rowSum;
      if (c == 0) (*job.rowCounts)[static_cast<std::size_t>(y)] = rowCount;
    }
  }
}

void runBand(const Job& job, Workspace& ws, int y0, int y1) {
  const int w = job.a.width;
  for (int x0 = 0; x0 < w; x0 += kStripWidth)
    runStrip(job, ws, {x0, std::min(kStripWidth, w - x0)}, y0, y1);
}

int threadCount(int requested, int height) {
  int n = requested > 0 ? requested : static_cast<int>(std::thread::hardware_concurrency());
  // Each band re-filters 2 kRadius rows: not worth it for bands of a few rows.
  return std::clamp(n, 1, std::max(1, height / 32));
}

// Both sources of one kind (floats or bytes), of the same size.
SsimResult ssimOf(const Source& a, const Source& b, const SsimOptions& options) {
  if (a.width < kSsimMinSide || a.height < kSsimMinSide)
    throw core::InputError(
        "SSIM needs images of at least " + core::sizeText(kSsimMinSide, kSsimMinSide) +
        " pixels (its Gaussian window), got " + core::sizeText(a.width, a.height));
  const int w = a.width;
  const int h = a.height;
  SsimResult result;
  if (options.map) result.map.assign(static_cast<std::size_t>(w) * h, 0.0f);
  std::vector<double> rowSums[3];
  for (auto& r : rowSums) r.assign(static_cast<std::size_t>(h), 0.0);
  if (options.mask && (options.mask->width != w || options.mask->height != h ||
                       options.mask->rgba.size() != static_cast<std::size_t>(w) * h * 4))
    throw core::InputError(
        "mask size differs: " + core::sizeText(options.mask->width, options.mask->height) +
        " vs the images' " + core::sizeText(w, h));
  std::vector<long> rowCounts(static_cast<std::size_t>(h), 0);
  const Job job{a,           b,          gaussianWeights(),
                rowSums,     &rowCounts, options.map ? result.map.data() : nullptr,
                options.mask};

  // Bands of at least kBandRows rows taken in turn by `n` threads: a thread that loses its core
  // to another process holds up one band, not half the image. Each band re-filters 2 kRadius
  // rows (4% at 256); the sums do not depend on the split.
  constexpr int kBandRows = 256;
  const int n = threadCount(options.threads, h);
  const int bands = std::max(n, h / kBandRows);
  std::vector<Workspace> workspaces(static_cast<std::size_t>(n));
  for (Workspace& ws : workspaces) {
    const int strip = std::min(kStripWidth, w);
    ws.padded.resize(static_cast<std::size_t>(kFields) * (strip + 2 * kRadius));
    ws.ring.resize(static_cast<std::size_t>(kTaps) * kFields * strip);
    ws.moments.resize(static_cast<std::size_t>(kFields) * strip);
    ws.ssim.resize(static_cast<std::size_t>(strip));
  }
  const auto bandStart = [&](int i) { return static_cast<int>(static_cast<long>(h) * i / bands); };
  core::forEachBand(
      bands,
      [&](int i, int worker) {
        runBand(job, workspaces[static_cast<std::size_t>(worker)], bandStart(i), bandStart(i + 1));
      },
      n);

  // Rows summed in order: the result is the same for every thread count.
  long counted = 0;
  for (int y = kRadius; y < h - kRadius; ++y) counted += rowCounts[static_cast<std::size_t>(y)];
  const double croppedPixels =
      counted > 0 ? static_cast<double>(counted) : std::numeric_limits<double>::quiet_NaN();
  for (int c = 0; c < 3; ++c) {
    double sum = 0.0;
    for (int y = kRadius; y < h - kRadius; ++y) sum += rowSums[c][static_cast<std::size_t>(y)];
    result.perChannel[static_cast<std::size_t>(c)] = sum / croppedPixels;
  }
  result.ssim = (result.perChannel[0] + result.perChannel[1] + result.perChannel[2]) / 3.0;
  return result;
}

}  // namespace

SsimResult structuralSimilarityDetailed(const core::Image& a, const core::Image& b,
                                        const SsimOptions& options) {
  requireSameSize(a, b);
  return ssimOf({a.rgba.data(), nullptr, a.width, a.height},
                {b.rgba.data(), nullptr, b.width, b.height}, options);
}

SsimResult structuralSimilarityDetailed(const ByteImage& a, const ByteImage& b,
                                        const SsimOptions& options) {
  requireSameSize(a, b);
  return ssimOf({nullptr, a.rgba.data(), a.width, a.height},
                {nullptr, b.rgba.data(), b.width, b.height}, options);
}

double structuralSimilarity(const ByteImage& a, const ByteImage& b, const SsimOptions& options) {
  return structuralSimilarityDetailed(a, b, options).ssim;
}

double structuralSimilarity(const core::Image& a, const core::Image& b,
                            const SsimOptions& options) {
  return structuralSimilarityDetailed(a, b, options).ssim;
}

}  // namespace phongdiff::compare
