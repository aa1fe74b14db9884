#pragma once
// The frame of reference of the vertex stage and shading (RenderOptions::coordinates,
// docs/accuracy-stability.md): float keeps its absolute precision near the frame's origin.
#include "phongdiff/scene/RenderOptions.hpp"
#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::software {

// World: 0; CameraRelative: the eye; LookAtRelative: the camera's lookat point.
glm::dvec3 frameOrigin(const scene::Scene& world, scene::Coordinates coordinates);

// The scene moved by -origin, in double: positions, lights, eye and lookat minus the
// origin, up, near/far and normals unchanged. The view matrix keeps its rotation (the
// same difference lookat - eye is normalised) and only loses translation; every shaded
// value is the same as in the world scene, but float sees small coordinates near origin.
scene::Scene moveOrigin(const scene::Scene& world, glm::dvec3 origin);

}  // namespace phongdiff::software
