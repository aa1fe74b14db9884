#pragma once
// The frame of reference of the vertex stage and shading (RenderOptions::coordinates,
// docs/accuracy.md, appendix B): float keeps its absolute precision near the frame's origin.
#include "phongdiff/scene/RenderOptions.hpp"
#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::scene {

// World: 0; CameraRelative: the eye; LookAtRelative: the camera's lookat point.
glm::dvec3 frameOrigin(const Scene& world, Coordinates coordinates);

// The scene moved by -origin, in double, without its meshes (every object keeps its name
// and material; its mesh is empty): lights, eye and lookat minus the origin, up and
// near/far unchanged. A renderer moves each vertex itself as it reads it, p - origin in
// double, rather than holding a second copy of every mesh; normals are unchanged. The view
// matrix keeps its rotation (the same difference lookat - eye is normalised) and only
// loses translation: every shaded value is the same as in the world scene, but float sees
// small coordinates near the origin.
Scene movedShell(const Scene& world, glm::dvec3 origin);

}  // namespace phongdiff::scene
