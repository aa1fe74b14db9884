#pragma once
// Loads and validates a scene file (docs/scene.md): meshes (files relative to the scene
// file, or built-in primitives), vertex normals, the camera with fitted
// near/far. Throws InputError for every fault, naming the file and the place.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::scene {

Scene loadScene(const std::string& path);

// The same from an already parsed document; baseDir resolves mesh files and
// sourceName is used in messages. The built-in default scene goes through here.
Scene loadScene(const nlohmann::json& doc, const std::string& baseDir,
                const std::string& sourceName);

// data/scenes/default.json, embedded in the library at build time.
Scene defaultScene();

}  // namespace phongdiff::scene
