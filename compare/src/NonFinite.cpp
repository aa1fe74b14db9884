#include "phongdiff/compare/NonFinite.hpp"

#include <cmath>
#include <stdexcept>

namespace phongdiff::compare {

long countNonFinitePixels(const core::Image& image) {
  long n = 0;
  for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4)
    if (!std::isfinite(image.rgba[i]) || !std::isfinite(image.rgba[i + 1]) ||
        !std::isfinite(image.rgba[i + 2]) || !std::isfinite(image.rgba[i + 3]))
      ++n;
  return n;
}

void refuseNonFinite(const core::Image& image, const std::string& renderer) {
  if (const long bad = countNonFinitePixels(image); bad > 0)
    throw std::logic_error(renderer + " wrote " + std::to_string(bad) +
                           " non-finite pixels for a scene the loader accepted");
}

}  // namespace phongdiff::compare
