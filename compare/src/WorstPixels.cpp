#include "phongdiff/compare/WorstPixels.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "phongdiff/core/ParallelBands.hpp"

namespace phongdiff::compare {

std::vector<MarkedPixel> worstPixels(const ErrorMap& map, int n, int spacing) {
  constexpr std::uint8_t kBoth = ErrorMap::kCoveredA | ErrorMap::kCoveredB;
  const bool flagged = !map.flags.empty();
  std::vector<MarkedPixel> worst;
  // n passes over the map (n is a handful): simpler than sorting every pixel, and a
  // strict > keeps the first pixel in row-major order on ties. Each pass runs in row bands
  // on every core; merging the bands' bests in band order with the same strict > gives
  // the pixel a single row-major walk would.
  constexpr int kBandRows = 64;
  const int bands = (map.height + kBandRows - 1) / kBandRows;
  std::vector<MarkedPixel> bandBest(static_cast<std::size_t>(bands));
  for (int k = 0; k < n; ++k) {
    core::forEachBand(bands, [&](int band) {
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
      bandBest[static_cast<std::size_t>(band)] = best;
    });
    MarkedPixel best;
    for (const MarkedPixel& b : bandBest)
      if (b.x >= 0 && b.error > best.error) best = b;
    if (best.x < 0) break;
    worst.push_back(best);
  }
  return worst;
}

}  // namespace phongdiff::compare
