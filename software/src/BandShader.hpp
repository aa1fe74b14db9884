#pragma once
// The shading pass over one band: each covered pixel is shaded once, for the triangle
// that won visibility there (deferred, so hidden fragments cost nothing; the colour is
// a pure function of triangle and pixel, hence identical to shading every fragment).
#include <cstdint>
#include <span>
#include <vector>

#include "ShadeTriangle.hpp"
#include "phongdiff/core/Image.hpp"
#include "phongdiff/scene/RenderOptions.hpp"
#include "phongdiff/software/SimdKernel.hpp"

namespace phongdiff::software {

// The shading pass reads a triangle by the index the winner buffer holds, from blocks of
// 2^kChunkIdBits triangles: index i is chunks[i >> kChunkIdBits][i & kChunkIdMask] (the
// pipeline hands it one band's winners in one array, cut into such blocks).
inline constexpr int kChunkIdBits = 13;
inline constexpr std::int32_t kChunkIdMask = (1 << kChunkIdBits) - 1;

template <typename T>
struct ShadeTriangles {
  std::span<const ShadeTriangle<T>* const> chunks;  // each chunk's first triangle
  const ShadeTriangle<T>& operator[](std::int32_t id) const {
    return chunks[static_cast<std::size_t>(id >> kChunkIdBits)][id & kChunkIdMask];
  }
};

template <typename T>
struct ShadeInputs {
  ShadeTriangles<T> shade;
  const std::vector<scene::PhongTerms<T>>* terms;  // per object
  scene::Vec3<T> eye;
  glm::vec3 background;
};

template <typename T>
class BandShader {
 public:
  // Writes framebuffer rows [y0, y1) into `image` (flipped to image rows) from the
  // winners of those rows (row y0 first). Kernel Avx2 (only where avx2Supported()) runs
  // phong and gouraud in float in eight lanes; flat, and every shading in double, have
  // the scalar pass only.
  template <SimdKernel Kernel>
  static void shade(const ShadeInputs<T>& in, scene::Shading shading,
                    scene::Interpolation interpolation, int y0, int y1, const std::int32_t* winner,
                    core::Image& image);
};

}  // namespace phongdiff::software
