#pragma once
#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::scene {

// docs/scene.md: each vertex normal is the normalised sum of the un-normalised face
// normals cross(b - a, c - a) of the faces using it (area-weighted).
// Rule for a (near) zero sum, the same in every renderer because it is computed
// here once: the unit normal of the largest incident face; a vertex with no
// incident face of non-zero area gets (0, 0, 0), which shades as ambient only.
void computeVertexNormals(Mesh& mesh);

// cross(b - a, c - a) of triangle t, not normalised (its length is twice the area).
glm::dvec3 faceNormal(const Mesh& mesh, std::size_t t);

}  // namespace phongdiff::scene
