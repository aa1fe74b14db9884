#pragma once
// The frame of reference of the vertex stage and shading (RenderOptions::coordinates,
// docs/accuracy-stability.md): float keeps its absolute precision near the frame's origin.
#include "phongdiff/scene/RenderOptions.hpp"
#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::scene {

// World: 0; CameraRelative: the eye; LookAtRelative: the camera's lookat point.
glm::dvec3 frameOrigin(const Scene& world, Coordinates coordinates);

// The scene moved by -origin, in double: positions, lights, eye and lookat minus the
// origin, up, near/far and normals unchanged. The view matrix keeps its rotation (the
// same difference lookat - eye is normalised) and only loses translation; every shaded
// value is the same as in the world scene, but float sees small coordinates near origin.
Scene moveOrigin(const Scene& world, glm::dvec3 origin);

// moveOrigin's scene without the meshes (every object keeps its name and material, its
// mesh is empty): for a renderer that moves each vertex itself, p - origin, as it reads
// it, rather than holding a second copy of every mesh.
Scene movedShell(const Scene& world, glm::dvec3 origin);

// The scene as every renderer sees it: moveOrigin(world, frameOrigin(world, coordinates)).
// Computed here once so that software and GL shade the very same numbers.
inline Scene inFrame(const Scene& world, Coordinates coordinates) {
  return moveOrigin(world, frameOrigin(world, coordinates));
}

}  // namespace phongdiff::scene
