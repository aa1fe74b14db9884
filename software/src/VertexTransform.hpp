#pragma once
// The float pipeline's per-vertex transform: clip position, the screen vertex setup needs,
// the clipper's outcode and the snapped window y. transformVertices is the scalar reference
// (VertexTransform.cpp, baseline flags); transformVerticesAvx2 (VertexTransformAvx2.cpp,
// -mavx2) gives the same bits eight vertices at a time. Call it only where avx2Supported().
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "FillConvention.hpp"
#include "TriangleSetup.hpp"

namespace phongdiff::software {

// The per-vertex rules, for the float and the double (oracle) pipeline alike. Templates
// that the AVX2 file does not instantiate: its lanes are written out.

// GLSL's mat4 * vec4(p, 1): col0 * x + col1 * y + col2 * z + col3, left to right.
template <typename M, typename V>
auto clipPosition(const M& m, const V& p) {
  return ((m[0] * p.x + m[1] * p.y) + m[2] * p.z) + m[3];
}

template <typename V>
bool finiteClip(const V& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

// The window position in float, as llvmpipe's draw module; the planes' position and 1/w
// in T from the clip position in T (the oracle's double; for float the same as `clip`),
// with the same operations, so that for float they equal the window's x and y.
template <typename T>
ScreenVertex<T> screenVertexOf(const glm::vec4& clip, const glm::vec<4, T, glm::defaultp>& clipT,
                               int width, int height, ViewportRounding rounding) {
  const float hw = 0.5f * static_cast<float>(width), hh = 0.5f * static_cast<float>(height);
  const float sy = kFramebufferYZeroTop ? -hh : hh;
  const T iw = T(1) / clipT.w;
  const WindowVertex window = windowVertex(clip, width, height, rounding);
  if constexpr (std::is_same_v<T, float>)
    return {window, iw};  // its x and y: the window's
  else
    return {window, iw, clipT.x * iw * T(hw) + T(hw), clipT.y * iw * T(sy) + T(hh)};
}

// For v < count: clip = mvp * (positions[v], 1) as GLSL's mat4 * vec4, column by column left
// to right; screen[v] = {windowVertex(clip, VertexStage), 1 / clip.w};
// code[v] = outcode(clip), or notFiniteCode where a clip coordinate is NaN or infinite;
// fixedY[v] = snapToFixed(screen[v].window.y).
void transformVertices(const glm::mat4& mvp, const glm::vec3* positions, std::size_t count,
                       int width, int height, std::uint32_t notFiniteCode,
                       ScreenVertex<float>* screen, std::uint32_t* code, std::int32_t* fixedY);

// The same in eight AVX2 lanes, no FMA: the same bits for every vertex, NaN and infinity
// included (a NaN's payload aside where two different NaNs meet: see
// VertexTransformAvx2Test).
void transformVerticesAvx2(const glm::mat4& mvp, const glm::vec3* positions, std::size_t count,
                           int width, int height, std::uint32_t notFiniteCode,
                           ScreenVertex<float>* screen, std::uint32_t* code, std::int32_t* fixedY);

}  // namespace phongdiff::software
