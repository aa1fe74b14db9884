#include "phongdiff/compare/WorstPixels.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "phongdiff/core/ParallelBands.hpp"

namespace phongdiff::compare {

namespace {

constexpr int kBandRows = 64;

// The best pixel of one band: eligible (covered in both), apart from every mark so far, the
// largest error (NaN as 1), the first in row-major order on ties.
MarkedPixel bandBest(const ErrorMap& map, int band, const std::vector<MarkedPixel>& worst,
                     int spacing) {
  constexpr std::uint8_t kBoth = ErrorMap::kCoveredA | ErrorMap::kCoveredB;
  const bool flagged = !map.flags.empty();
  MarkedPixel best;
  const int y1 = std::min(map.height, (band + 1) * kBandRows);
  for (int y = band * kBandRows; y < y1; ++y) {
    for (int x = 0; x < map.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * map.width + x;
      if (flagged && (map.flags[i] & kBoth) != kBoth) continue;
      const float e = std::isnan(map.error[i]) ? 1.0f : map.error[i];
      if (!(e > best.error)) continue;
      bool apart = true;
      for (const MarkedPixel& w : worst)
        if (std::abs(w.x - x) <= spacing && std::abs(w.y - y) <= spacing) apart = false;
      if (apart) best = {x, y, e};
    }
  }
  return best;
}

}  // namespace

std::vector<MarkedPixel> worstPixels(const ErrorMap& map, int n, int spacing) {
  std::vector<MarkedPixel> worst;
  if (n <= 0) return worst;
  // n greedy picks (n is a handful), each the best band's best with a strict > across bands
  // in band order: the pixel a single row-major walk would pick. The first pass, in row bands
  // on every core, gives each band's largest error; a later pick looks only at the bands
  // that could hold it (a band whose largest error is below the best found so far cannot,
  // nor one equal to it that comes later), which after the first pick is a few bands.
  const int bands = (map.height + kBandRows - 1) / kBandRows;
  std::vector<MarkedPixel> first(static_cast<std::size_t>(bands));
  core::forEachBand(bands, [&](int band) {
    first[static_cast<std::size_t>(band)] = bandBest(map, band, worst, spacing);
  });
  std::vector<int> order;  // the bands with an eligible pixel, largest error first
  for (int b = 0; b < bands; ++b)
    if (first[static_cast<std::size_t>(b)].x >= 0) order.push_back(b);
  std::stable_sort(order.begin(), order.end(), [&](int p, int q) {
    return first[static_cast<std::size_t>(p)].error > first[static_cast<std::size_t>(q)].error;
  });
  for (int k = 0; k < n; ++k) {
    MarkedPixel best;
    int bestBand = bands;
    for (const int b : order) {
      const float top = first[static_cast<std::size_t>(b)].error;
      if (top < best.error || (top == best.error && b > bestBand)) break;
      const MarkedPixel c =
          k == 0 ? first[static_cast<std::size_t>(b)] : bandBest(map, b, worst, spacing);
      if (c.x >= 0 && (c.error > best.error || (c.error == best.error && b < bestBand))) {
        best = c;
        bestBand = b;
      }
    }
    if (best.x < 0) break;
    worst.push_back(best);
  }
  return worst;
}

}  // namespace phongdiff::compare
