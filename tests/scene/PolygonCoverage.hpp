#pragma once
// Whether the triangles of a polygon cover it exactly once: their areas add up to the
// polygon's, no two overlap inside, and each lies inside the polygon. The polygon is given
// by its vertices in its own plane (2D) and its outline as vertex indices in order (a
// bridged hole runs in and back along one edge); triangles index the vertices too.
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace phongdiff::scene::test {

// Twice the signed area of an outline (counter-clockwise positive).
double twiceSignedArea(const std::vector<glm::dvec2>& outline);

// "" when `triangles` cover the polygon exactly once (areas within `relTol` of each other),
// otherwise what is wrong ("triangle 3 overlaps triangle 5").
std::string coverageProblem(const std::vector<glm::dvec2>& vertices,
                            const std::vector<unsigned>& outline,
                            const std::vector<glm::uvec3>& triangles, double relTol = 1e-9);

}  // namespace phongdiff::scene::test
