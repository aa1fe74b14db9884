#pragma once
// A render: float RGBA, row 0 at the top (docs/metrics.md). RGB is the shaded colour
// or the background; alpha is coverage (1 covered, 0 background).
#include <cstdint>
#include <vector>

namespace phongdiff::core {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;  // 4 floats per pixel, row-major, row 0 at the top
  // Optional: index of the visible triangle per pixel (counted over all objects
  // in scene order), -1 for background; empty when the renderer did not write it.
  std::vector<std::int32_t> primitive;

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0.0f) {}

  float* pixel(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
  const float* pixel(int x, int y) const {
    return &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
  }
};

}  // namespace phongdiff::core
