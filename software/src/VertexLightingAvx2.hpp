#pragma once
// Gouraud's vertex lighting in eight AVX2 lanes (VertexLightingAvx2.cpp, compiled with
// -mavx2): lit[v] is scene::phongShade<float> of vertex v, bit for bit (the lane rules of
// PhongModel.hpp). Call only where avx2Supported().
#include <cstddef>

#include <glm/vec3.hpp>

#include "phongdiff/scene/PhongModel.hpp"

namespace phongdiff::software {

void lightVerticesAvx2(const scene::PhongTerms<float>& terms, const glm::vec3* positions,
                       const glm::vec3* normals, const glm::vec3* colours, const glm::vec3& eye,
                       std::size_t count, glm::vec3* lit);

}  // namespace phongdiff::software
