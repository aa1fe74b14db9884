#include "VertexTransform.hpp"

#include <cmath>

#include "phongdiff/software/Clipper.hpp"
#include "phongdiff/software/FillConvention.hpp"

namespace phongdiff::software {

namespace {

// GLSL's mat4 * vec4(p, 1): col0 * x + col1 * y + col2 * z + col3, left to right.
glm::vec4 transform(const glm::mat4& m, const glm::vec3& p) {
  return ((m[0] * p.x + m[1] * p.y) + m[2] * p.z) + m[3];
}

bool finite(const glm::vec4& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

}  // namespace

void transformVertices(const glm::mat4& mvp, const glm::vec3* positions, std::size_t count,
                       int width, int height, std::uint32_t notFiniteCode,
                       ScreenVertex<float>* screen, std::uint32_t* code, std::int32_t* fixedY) {
  // Pipeline<float>::screenVertex: the planes' x and y are the window's, by the same operations.
  const float hw = 0.5f * static_cast<float>(width), hh = 0.5f * static_cast<float>(height);
  const float sy = kFramebufferYZeroTop ? -hh : hh;
  for (std::size_t v = 0; v < count; ++v) {
    const glm::vec4 clip = transform(mvp, positions[v]);
    const float iw = 1.0f / clip.w;
    screen[v] = {windowVertex(clip, width, height), clip.x * iw * hw + hw, clip.y * iw * sy + hh,
                 iw};
    code[v] = finite(clip) ? outcode(clip) : notFiniteCode;
    fixedY[v] = snapToFixed(screen[v].window.y);
  }
}

}  // namespace phongdiff::software
