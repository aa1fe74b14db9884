#pragma once
// Small scenes built in code for the GL reference tests: a camera at (0, 0, 5)
// looking at the origin, and helpers to add triangles and find the pixel of a point.
#include <glm/glm.hpp>

#include "phongdiff/core/Image.hpp"
#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::gl_reference::test {

// width x height image, background (0.25, 0.5, 0.75), fovy 60 degrees, near 0.1,
// far 100, ambient (0.2, 0.2, 0.2), no lights, no objects.
scene::Scene emptyScene(int width, int height);

// Appends an object holding the given triangles (a, b, c each), one colour per
// vertex, normals from scene::computeVertexNormals.
void addObject(scene::Scene& s, const std::vector<glm::dvec3>& corners, glm::dvec3 color,
               const scene::Material& material = {});

// Image pixel (column, row with row 0 at the top) whose centre is nearest to the
// projection of world point p.
glm::ivec2 pixelOf(const scene::Scene& s, glm::dvec3 p);

// The world point on the plane through a with normal n seen through the centre of
// image pixel px (double precision ray cast).
glm::dvec3 pointUnderPixel(const scene::Scene& s, glm::ivec2 px, glm::dvec3 a, glm::dvec3 n);

const float* rgbaAt(const core::Image& image, glm::ivec2 px);
int triangleAt(const core::Image& image, glm::ivec2 px);

}  // namespace phongdiff::gl_reference::test
