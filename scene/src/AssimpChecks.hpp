#pragma once
// Private to the assimp importers (binary STL, glTF): what assimp returns is checked before
// its post-processing runs on it, since that indexes vertex arrays with the face indices
// unchecked.
#include <string>

struct aiScene;

namespace phongdiff::scene::detail {

// Every mesh has its vertex and face arrays, finite positions and colours, and face indices
// below its vertex count; otherwise InputError naming `path`, the mesh, vertex or face.
void validateAssimpScene(const aiScene& scene, const std::string& path);

}  // namespace phongdiff::scene::detail
