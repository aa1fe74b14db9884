#include "phongdiff/compare/AntiAliasing.hpp"

#include "AntiAliasing.hpp"

namespace phongdiff::compare {

bool isAntiAliased(const core::Image& image, const core::Image& other, int x, int y) {
  return aa::antiAliased(FloatPixels{image.rgba.data(), image.width, image.height},
                         FloatPixels{other.rgba.data(), other.width, other.height}, x, y);
}

bool isAntiAliased(const ByteImage& image, const ByteImage& other, int x, int y) {
  static const float* const kValue = [] {
    static float v[256];
    for (int k = 0; k < 256; ++k) v[k] = static_cast<float>(k / 255.0);
    return v;
  }();
  return aa::antiAliased(BytePixels{image.rgba.data(), image.width, image.height, kValue},
                         BytePixels{other.rgba.data(), other.width, other.height, kValue}, x, y);
}

}  // namespace phongdiff::compare
