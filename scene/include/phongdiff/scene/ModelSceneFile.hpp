#pragma once
// The scene built around a model file, as a scene file (docs/scene.md, "Keeping the built
// scene"): what --scene-out writes, for the user to edit and keep. It loads back to the
// same scene: the camera by eye, look-at point, up and field of view (near/far are fitted
// again, to the same bounds), the rig's lights, the material and the image written out.
#include <string>

#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::scene {

// The JSON text of `scene`, built from a model file (scene.modelFile not empty), to be
// written at `outPath`: the mesh file named relative to outPath's folder. Throws
// std::logic_error for a scene that was not built around a model file.
std::string modelSceneFileText(const Scene& scene, const std::string& outPath);

}  // namespace phongdiff::scene
