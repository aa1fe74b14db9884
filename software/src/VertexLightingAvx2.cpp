#include "VertexLightingAvx2.hpp"

#include <algorithm>

#include "phongdiff/scene/Float8.hpp"

namespace phongdiff::software {

namespace {

using scene::Float8;
using scene::Vec3x8;

static_assert(sizeof(glm::vec3) == 3 * sizeof(float));

// Eight consecutive vec3 (24 floats from p) as three lanes of x, y and z.
Vec3x8 load8(const glm::vec3* p) {
  const float* f = &p->x;
  const __m256i index = _mm256_setr_epi32(0, 3, 6, 9, 12, 15, 18, 21);
  return {Float8(_mm256_i32gather_ps(f, index, 4)), Float8(_mm256_i32gather_ps(f + 1, index, 4)),
          Float8(_mm256_i32gather_ps(f + 2, index, 4))};
}

// The first n of eight vertices from p, the last repeated into the unused lanes.
Vec3x8 loadPartial(const glm::vec3* p, std::size_t n) {
  glm::vec3 padded[8];
  for (std::size_t i = 0; i < 8; ++i) padded[i] = p[std::min(i, n - 1)];
  return load8(padded);
}

}  // namespace

void lightVerticesAvx2(const scene::PhongTerms<float>& terms, const glm::vec3* positions,
                       const glm::vec3* normals, const glm::vec3* colours, const glm::vec3& eye,
                       std::size_t count, glm::vec3* lit) {
  const Vec3x8 e(eye);
  for (std::size_t v = 0; v < count; v += 8) {
    const std::size_t n = std::min<std::size_t>(8, count - v);
    const bool full = n == 8;
    const Vec3x8 p = full ? load8(positions + v) : loadPartial(positions + v, n);
    const Vec3x8 N = full ? load8(normals + v) : loadPartial(normals + v, n);
    const Vec3x8 c = full ? load8(colours + v) : loadPartial(colours + v, n);
    const Vec3x8 I = scene::phongShadeLanes<Float8>(terms, p, N, c, e);
    alignas(32) float x[8], y[8], z[8];
    I.x.store(x);
    I.y.store(y);
    I.z.store(z);
    for (std::size_t i = 0; i < n; ++i) lit[v + i] = glm::vec3(x[i], y[i], z[i]);
  }
}

}  // namespace phongdiff::software
