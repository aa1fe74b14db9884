#pragma once
// transformVertices (VertexTransform.hpp) in eight AVX2 lanes (VertexTransformAvx2.cpp,
// compiled with -mavx2, no FMA): the same bits for every vertex, NaN and infinity included
// (a NaN's payload aside where two different NaNs meet: see VertexTransformAvx2Test).
// Call only where avx2Supported().
#include <cstddef>
#include <cstdint>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "phongdiff/software/TriangleSetup.hpp"

namespace phongdiff::software {

void transformVerticesAvx2(const glm::mat4& mvp, const glm::vec3* positions, std::size_t count,
                           int width, int height, std::uint32_t notFiniteCode,
                           ScreenVertex<float>* screen, std::uint32_t* code, std::int32_t* fixedY);

}  // namespace phongdiff::software
