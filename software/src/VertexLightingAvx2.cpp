#include "VertexLightingAvx2.hpp"

#include <algorithm>

#include "LaneTranspose.hpp"
#include "phongdiff/scene/Float8.hpp"

namespace phongdiff::software {

namespace {

using scene::Float8;
using scene::Vec3x8;

static_assert(sizeof(glm::vec3) == 3 * sizeof(float));

// Eight consecutive vec3 as three lanes of x, y and z.
Vec3x8 load8(const glm::vec3* p) {
  __m256 x, y, z;
  loadVec3x8(&p->x, x, y, z);
  return {Float8(x), Float8(y), Float8(z)};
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
    if (full) {
      storeVec3x8(&lit[v].x, I.x.v, I.y.v, I.z.v);
      continue;
    }
    glm::vec3 out[8];
    storeVec3x8(&out[0].x, I.x.v, I.y.v, I.z.v);
    for (std::size_t i = 0; i < n; ++i) lit[v + i] = out[i];
  }
}

}  // namespace phongdiff::software
