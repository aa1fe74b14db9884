#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/scene/MeshImport.hpp"
#include "phongdiff/scene/ModelSceneFile.hpp"
#include "phongdiff/scene/SceneLoader.hpp"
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

// kTriangle's buffer as bytes: positions, COLOR_0 and the indices, padded to 92 bytes.
std::string triangleBuffer() {
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const float colours[12] = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1};
  const std::uint16_t indices[4] = {0, 1, 2, 0};
  std::string b;
  b.append(reinterpret_cast<const char*>(positions), sizeof positions);
  b.append(reinterpret_cast<const char*>(colours), sizeof colours);
  b.append(reinterpret_cast<const char*>(indices), sizeof indices);
  return b;
}

std::string le32(std::uint32_t v) {
  std::string b(4, '\0');
  for (int k = 0; k < 4; ++k) b[static_cast<std::size_t>(k)] = static_cast<char>(v >> (8 * k));
  return b;
}

// kTriangle as a GLB, its JSON chunk `extra` spaces longer and padded to 4 bytes or not.
std::string triangleGlb(bool padJson) {
  std::string json = kTriangle;
  const std::size_t at = json.find(", \"uri\"");
  json.erase(at, json.find('}', at) - at);   // the buffer is the BIN chunk
  while (json.size() % 4 != 2) json += ' ';  // 2 bytes short of a multiple of 4
  if (padJson) json += "  ";
  const std::string bin = triangleBuffer();
  std::string chunks = le32(static_cast<std::uint32_t>(json.size())) + "JSON" + json +
                       le32(static_cast<std::uint32_t>(bin.size())) + std::string("BIN\0", 4) + bin;
  return "glTF" + le32(2) + le32(static_cast<std::uint32_t>(12 + chunks.size())) + chunks;
}

TEST(GltfImport, GlbWithAnUnpaddedJsonChunkIsReadAsIfPadded) {
  const test::TempDir dir;
  const MeshFile unpadded = readMeshFile(dir.write("unpadded.glb", triangleGlb(false)));
  const MeshFile padded = readMeshFile(dir.write("padded.glb", triangleGlb(true)));
  for (const MeshFile* f : {&unpadded, &padded}) {
    ASSERT_EQ(f->parts.size(), 1u);
    ASSERT_EQ(f->parts[0].mesh.positions.size(), 3u);
    EXPECT_EQ(f->parts[0].mesh.positions[1], glm::dvec3(12, 0, 0));
    EXPECT_EQ(f->parts[0].mesh.colors[2], glm::dvec3(0, 0, 1));
  }
  EXPECT_THAT(unpadded.summary.notes.back(), HasSubstr("JSON chunk was not padded to 4 bytes"));
  for (const std::string& note : padded.summary.notes)
    EXPECT_THAT(note, ::testing::Not(HasSubstr("padded")));
}

TEST(GltfImport, Gltf1BinaryThatAssimpCannotReadIsRefusedNamingTheVersion) {
  const test::TempDir dir;
  const std::string path = dir.write("old.glb", "glTF" + le32(1) + le32(20) + le32(0) + le32(0));
  try {
    readMeshFile(path);
    FAIL() << "accepted";
  } catch (const core::InputError& e) {
    EXPECT_THAT(std::string(e.what()),
                HasSubstr(path + ": glTF 1.0 binary (KHR_binary_glTF): assimp: "));
  }
}

TEST(GltfImport, ModelFileOfSeveralNodesIsOneNamedObjectPerNode) {
  // kTriangle's mesh placed twice: by "leaf" (scale 2 under "parent") and by "twin".
  std::string text = kTriangle;
  const std::string nodes = R"("nodes": [0])";
  text.replace(text.find(nodes), nodes.size(), R"("nodes": [0, 2])");
  const std::string leaf = R"({"name": "leaf", "mesh": 0, "scale": [2, 2, 2]})";
  text.replace(text.find(leaf), leaf.size(),
               leaf + R"(, {"name": "twin", "mesh": 0, "translation": [0, 0, -3]})");
  const test::TempDir dir;
  const std::string path = dir.write("two.gltf", text);
  const Scene s = loadScene(path);
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].name, "leaf");
  EXPECT_EQ(s.objects[1].name, "twin");
  EXPECT_EQ(s.objects[1].mesh.positions[0], glm::dvec3(0, 0, -3));
  EXPECT_EQ(s.objects[0].material.kd, s.objects[1].material.kd);
  // The scene it writes names the file again and loads back to the same objects.
  const std::string out = dir.file("two.json");
  const Scene back = loadScene(dir.write("two.json", modelSceneFileText(s, out)));
  ASSERT_EQ(back.objects.size(), 2u);
  EXPECT_EQ(back.objects[1].name, "twin");
  EXPECT_EQ(back.camera.eye, s.camera.eye);
}

TEST(GltfImport, GlbChunkLongerThanTheFileIsRefusedBeforeAssimpAllocatesIt) {
  // The JSON chunk declares 0x51010000 bytes (1.36 GB) in a 52-byte file.
  std::string glb = triangleGlb(true);
  glb.replace(12, 4, le32(0x51010000));
  const test::TempDir dir;
  const std::string path = dir.write("long.glb", glb);
  try {
    readMeshFile(path);
    FAIL() << "accepted";
  } catch (const core::InputError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr(path + ": chunk 0: declares 1359020032 bytes"));
  }
}

TEST(GltfImport, GltfFileIsReadAsGltfOnlyNotByAnotherFormatsReader) {
  // A PLY header in a .gltf: refused by the glTF 2.0 importer, not handed to assimp's PLY
  // reader (which took minutes on a damaged header found by fuzzing).
  const test::TempDir dir;
  const std::string path =
      dir.write("ply.gltf",
                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_THROW(readMeshFile(path), core::InputError);
}

}  // namespace
}  // namespace phongdiff::scene
