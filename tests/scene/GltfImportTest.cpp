#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/scene/MeshImport.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::scene {
namespace {

using ::testing::HasSubstr;

// One triangle (0 0 0, 1 0 0, 0 1 0) with COLOR_0 red, green, blue, a material of
// baseColorFactor (0.5, 0.25, 1) and a metallic factor, placed by node "leaf" (scale 2)
// under node "parent" (translation 10 0 0); its buffer is a data URI.
const char* const kTriangle =
    R"gltf({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"name": "parent", "translation": [10, 0, 0], "children": [1]}, {"name": "leaf", "mesh": 0, "scale": [2, 2, 2]}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "COLOR_0": 1}, "indices": 2, "material": 0}]}], "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.25, 1, 1], "metallicFactor": 0.3}}], "buffers": [{"byteLength": 92, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAACAPwAAAAAAAAAAAACAPwAAAAAAAIA/AAAAAAAAgD8AAAAAAAAAAAAAgD8AAIA/AAABAAIAAAA="}], "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 48}, {"buffer": 0, "byteOffset": 84, "byteLength": 6}], "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}, {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC4"}, {"bufferView": 2, "componentType": 5123, "count": 3, "type": "SCALAR"}]})gltf";

TEST(GltfImport, NodeTransformsColoursAndTheMaterialNote) {
  const test::TempDir dir;
  const MeshFile f = readMeshFile(dir.write("tri.gltf", kTriangle));
  ASSERT_EQ(f.parts.size(), 1u);
  EXPECT_EQ(f.parts[0].name, "leaf");
  const Mesh& m = f.parts[0].mesh;
  ASSERT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.positions[0], glm::dvec3(10, 0, 0));
  EXPECT_EQ(m.positions[1], glm::dvec3(12, 0, 0));
  EXPECT_EQ(m.positions[2], glm::dvec3(10, 2, 0));
  ASSERT_EQ(m.colors.size(), 3u);
  EXPECT_EQ(m.colors[0], glm::dvec3(0.5, 0, 0));  // COLOR_0 times baseColorFactor
  EXPECT_EQ(m.colors[1], glm::dvec3(0, 0.25, 0));
  EXPECT_EQ(m.colors[2], glm::dvec3(0, 0, 1));
  ASSERT_EQ(m.triangles.size(), 1u);
  EXPECT_EQ(m.triangles[0], glm::uvec3(0, 1, 2));
  ASSERT_EQ(f.summary.notes.size(), 1u);
  EXPECT_THAT(f.summary.notes[0],
              HasSubstr("metallic/roughness ignored (the model here is Phong)"));
}

TEST(GltfImport, MissingExternalBufferIsNamed) {
  const test::TempDir dir;
  std::string text = kTriangle;
  const std::size_t at = text.find("data:");
  text.replace(at, text.find('"', at) - at, "missing.bin");
  const std::string path = dir.write("ext.gltf", text);
  try {
    readMeshFile(path);
    FAIL() << "accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              dir.file("missing.bin") + ": cannot read: No such file or directory");
  }
}

TEST(GltfImport, TruncatedFileIsRefused) {
  const test::TempDir dir;
  const std::string text = kTriangle;
  EXPECT_THROW(readMeshFile(dir.write("cut.gltf", text.substr(0, text.size() / 2))),
               core::InputError);
  EXPECT_THROW(readMeshFile(dir.write("cut.glb", "glTF\x02\0\0\0")), core::InputError);
}

}  // namespace
}  // namespace phongdiff::scene
