#include "phongdiff/diagnose/ImageMistakes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace phongdiff::diagnose {

namespace {

// Swaps pixel i with pixel j: its four floats and its triangle id.
void swapPixels(core::Image& image, std::size_t i, std::size_t j) {
  for (int k = 0; k < 4; ++k) std::swap(image.rgba[i * 4 + k], image.rgba[j * 4 + k]);
  if (!image.primitive.empty()) std::swap(image.primitive[i], image.primitive[j]);
}

template <typename F>
void forEachRgb(core::Image& image, F f) {
  for (std::size_t i = 0; i < image.rgba.size(); i += 4)
    for (int k = 0; k < 3; ++k) image.rgba[i + k] = f(image.rgba[i + k]);
}

}  // namespace

void mirrorX(core::Image& image) {
  const std::size_t w = static_cast<std::size_t>(image.width);
  for (std::size_t y = 0; y < static_cast<std::size_t>(image.height); ++y)
    for (std::size_t x = 0; x < w / 2; ++x) swapPixels(image, y * w + x, y * w + (w - 1 - x));
}

void flipY(core::Image& image) {
  const std::size_t w = static_cast<std::size_t>(image.width);
  const std::size_t h = static_cast<std::size_t>(image.height);
  for (std::size_t y = 0; y < h / 2; ++y)
    for (std::size_t x = 0; x < w; ++x) swapPixels(image, y * w + x, (h - 1 - y) * w + x);
}

void swapRb(core::Image& image) {
  for (std::size_t i = 0; i < image.rgba.size(); i += 4)
    std::swap(image.rgba[i], image.rgba[i + 2]);
}

void saturate(core::Image& image) {
  forEachRgb(image, [](float v) { return std::clamp(v, 0.0f, 1.0f); });
}

void wrapEightBit(core::Image& image) {
  forEachRgb(image, [](float v) {
    if (!(v > 0.0f)) return 0.0f;
    // Values above any 8-bit sum wrap like smaller ones; the cap keeps the cast defined.
    const double q = std::floor(std::min(double(v), 1e9) * 255.0 + 0.5);
    return static_cast<float>(static_cast<std::int64_t>(q) % 256) / 255.0f;
  });
}

void gammaEncode(core::Image& image) {
  forEachRgb(image, [](float v) {
    const double c = std::clamp(double(v), 0.0, 1.0);
    return static_cast<float>(c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055);
  });
}

}  // namespace phongdiff::diagnose
