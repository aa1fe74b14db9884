#pragma once
// Built-in meshes so that scenes need no data file. Each is centred at the
// origin, wound counter-clockwise seen from outside (cross(b - a, c - a) points
// out), and shares vertices between neighbouring faces so that vertex normals
// are smooth; the cube has separate vertices per face so that its faces stay flat.
// Normals are not filled in: the loader computes them after transforming.
// Parameters out of range throw std::invalid_argument (the loader validates first
// and reports the JSON path).
#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::scene {

// Y is the polar axis. rings >= 2 latitude bands, segments >= 3 longitude slices;
// one vertex at each pole: 2 + (rings - 1) * segments vertices,
// 2 * segments * (rings - 1) triangles.
Mesh uvSphere(int rings, int segments, double radius);

// Icosahedron with each triangle split in four `subdivisions` times (0..8), vertices
// pushed onto the sphere: 10 * 4^s + 2 vertices, 20 * 4^s triangles.
Mesh icosphere(int subdivisions, double radius);

// Ring around the Y axis in the XZ plane. rings >= 3 steps around the Y axis,
// segments >= 3 steps around the tube, 0 < minor < major:
// rings * segments vertices, 2 * rings * segments triangles.
Mesh torus(double majorRadius, double minorRadius, int rings, int segments);

// Square of side `size` in the XZ plane (y = 0) facing +Y, split into
// subdivisions x subdivisions quads: (s + 1)^2 vertices, 2 s^2 triangles.
Mesh plane(double size, int subdivisions);

// Axis-aligned cube of side `size`: 24 vertices (4 per face), 12 triangles.
Mesh cube(double size);

}  // namespace phongdiff::scene
