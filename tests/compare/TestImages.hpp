#pragma once
// Small synthetic renders for the compare tests.
#include <cstdint>

#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare::test {

inline core::Image filled(int w, int h, float r, float g, float b, float a = 1.0f) {
  core::Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = image.pixel(x, y);
      p[0] = r;
      p[1] = g;
      p[2] = b;
      p[3] = a;
    }
  return image;
}

// Every pixel grey `v` (R = G = B), alpha `a`.
inline core::Image grey(int w, int h, float v, float a = 1.0f) {
  return filled(w, h, v, v, v, a);
}

// Covered (alpha 1, grey 0.5) where x < split, white background elsewhere.
inline core::Image leftCovered(int w, int h, int split) {
  core::Image image = filled(w, h, 1.0f, 1.0f, 1.0f, 0.0f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < split; ++x) {
      float* p = image.pixel(x, y);
      p[0] = p[1] = p[2] = 0.5f;
      p[3] = 1.0f;
    }
  return image;
}

// Every pixel's triangle id set to `id` (-1 where alpha <= 0.5: background).
inline core::Image withIds(core::Image image, std::int32_t id) {
  image.primitive.assign(static_cast<std::size_t>(image.width) * image.height, id);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (!(image.pixel(x, y)[3] > 0.5f))
        image.primitive[static_cast<std::size_t>(y) * image.width + x] = -1;
  return image;
}

}  // namespace phongdiff::compare::test
