#pragma once
// Loads and validates a scene file (docs/scene.md): meshes (files relative to the scene
// file, or built-in primitives), vertex normals, the camera with fitted
// near/far. Throws InputError for every fault, naming the file and the place.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "phongdiff/scene/Framing.hpp"
#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::scene {

// A model file (isMeshFile: .obj .off .ply .stl .gltf .glb) is a scene too: its one object
// with the default material, framed from the defaults' view, lit by the default rig, in an
// image of the defaults' size or 512 x 512 (Framing.hpp). A scene file may leave out
// "camera" (framed the same way) and "lights" (the rig; "ambient" may then go too).
Scene loadScene(const std::string& path);
Scene loadScene(const std::string& path, const SceneDefaults& defaults);

// The same from an already parsed document; baseDir resolves mesh files and
// sourceName is used in messages. The built-in default scene goes through here.
Scene loadScene(const nlohmann::json& doc, const std::string& baseDir,
                const std::string& sourceName);
Scene loadScene(const nlohmann::json& doc, const std::string& baseDir,
                const std::string& sourceName, const SceneDefaults& defaults);

// data/scenes/default.json, embedded in the library at build time.
Scene defaultScene();

}  // namespace phongdiff::scene
