// The mesh readers: OBJ and OFF on text in memory; PLY, STL and glTF (.gltf, .glb) on a file.
#include <string>

#include "FuzzInputs.hpp"
#include "Promises.hpp"
#include "Scratch.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/scene/MeshImport.hpp"

namespace phongdiff::fuzz {

namespace {

std::string_view asText(Bytes data) {
  return {reinterpret_cast<const char*>(data.data()), data.size()};
}

// parseObj and parseOff may return a mesh without triangles (importMesh refuses it).
Outcome checked(const scene::Mesh& mesh, const std::string& where) {
  if (mesh.triangles.empty()) return Outcome::kRefused;
  checkMesh(mesh, where, false);
  return Outcome::kAccepted;
}

}  // namespace

Outcome objReaderInput(Bytes data) {
  try {
    return checked(scene::parseObj(asText(data), "fuzz.obj"), "fuzz.obj");
  } catch (const core::InputError&) {
    return Outcome::kRefused;
  }
}

Outcome offReaderInput(Bytes data) {
  try {
    return checked(scene::parseOff(asText(data), "fuzz.off"), "fuzz.off");
  } catch (const core::InputError&) {
    return Outcome::kRefused;
  }
}

Outcome meshImportInput(Bytes data) {
  if (data.empty()) return Outcome::kRefused;
  // 'G' glTF, 'B' binary glTF (glb), else even PLY, odd STL.
  const std::string name = data[0] == 'G'     ? "mesh.gltf"
                           : data[0] == 'B'   ? "mesh.glb"
                           : data[0] % 2 == 0 ? "mesh.ply"
                                              : "mesh.stl";
  const std::string path = writeScratchFile(name, asText(data.subspan(1)));
  try {
    return checked(scene::importMesh(path), name);
  } catch (const core::InputError&) {
    return Outcome::kRefused;
  }
}

}  // namespace phongdiff::fuzz
