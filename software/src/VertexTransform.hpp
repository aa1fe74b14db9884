#pragma once
// The float pipeline's per-vertex transform: clip position, the screen vertex setup needs,
// the clipper's outcode and the snapped window y. transformVertices is the scalar reference
// (VertexTransform.cpp, baseline flags); transformVerticesAvx2 (VertexTransformAvx2.cpp,
// -mavx2) gives the same bits eight vertices at a time. Call it only where avx2Supported().
#include <cstddef>
#include <cstdint>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "phongdiff/software/TriangleSetup.hpp"

namespace phongdiff::software {

// For v < count: clip = mvp * (positions[v], 1) as GLSL's mat4 * vec4, column by column left
// to right; screen[v] = {windowVertex(clip), its window x and y, 1 / clip.w};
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
