#include "phongdiff/compare/NonFinite.hpp"

#include <cmath>

namespace phongdiff::compare {

long countNonFinitePixels(const core::Image& image) {
  long n = 0;
  for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4)
    if (!std::isfinite(image.rgba[i]) || !std::isfinite(image.rgba[i + 1]) ||
        !std::isfinite(image.rgba[i + 2]) || !std::isfinite(image.rgba[i + 3]))
      ++n;
  return n;
}

}  // namespace phongdiff::compare
