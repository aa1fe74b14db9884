#include "VertexTransform.hpp"

#include "Clipper.hpp"

namespace phongdiff::software {

void transformVertices(const glm::mat4& mvp, const glm::vec3* positions, std::size_t count,
                       int width, int height, std::uint32_t notFiniteCode,
                       ScreenVertex<float>* screen, std::uint32_t* code, std::int32_t* fixedY) {
  for (std::size_t v = 0; v < count; ++v) {
    const glm::vec4 clip = clipPosition(mvp, positions[v]);
    screen[v] = screenVertexOf(clip, clip, width, height, ViewportRounding::VertexStage);
    code[v] = finiteClip(clip) ? outcode(clip) : notFiniteCode;
    fixedY[v] = snapToFixed(screen[v].window.y);
  }
}

}  // namespace phongdiff::software
