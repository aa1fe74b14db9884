#include "FlipSrgb.hpp"

#include <array>
#include <cmath>

namespace phongdiff::compare {

const float* srgbTable() {
  static const std::array<float, 256> kTable = [] {
    std::array<float, 256> v{};
    for (int k = 0; k < 256; ++k) {
      const float c = static_cast<float>(k) / 255.0f;
      v[static_cast<std::size_t>(k)] =
          c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
    }
    return v;
  }();
  return kTable.data();
}

}  // namespace phongdiff::compare
