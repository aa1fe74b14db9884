#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "MeshTopology.hpp"
#include "phongdiff/scene/InputError.hpp"
#include "phongdiff/scene/MeshImport.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::scene {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

TEST(AssimpImport, PlyWithVertexColoursAndAQuad) {
  const phongdiff::test::TempDir dir;
  const std::string path =
      dir.write("quad.ply",
                "ply\n"
                "format ascii 1.0\n"
                "element vertex 4\n"
                "property float x\nproperty float y\nproperty float z\n"
                "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                "element face 1\n"
                "property list uchar int vertex_indices\n"
                "end_header\n"
                "0 0 0 255 0 0\n"
                "1 0 0 0 255 0\n"
                "1 1 0 0 0 255\n"
                "0 1 0 255 255 255\n"
                "4 0 1 2 3\n");
  const Mesh m = importMesh(path);
  ASSERT_EQ(m.positions.size(), 4u);
  ASSERT_EQ(m.triangles.size(), 2u);
  ASSERT_EQ(m.colors.size(), 4u);
  // Each vertex keeps its colour, whatever order assimp puts the vertices in.
  for (std::size_t v = 0; v < 4; ++v) {
    const glm::dvec3 p = m.positions[v];
    const glm::dvec3 expected = p == glm::dvec3(0, 0, 0)   ? glm::dvec3(1, 0, 0)
                                : p == glm::dvec3(1, 0, 0) ? glm::dvec3(0, 1, 0)
                                : p == glm::dvec3(1, 1, 0) ? glm::dvec3(0, 0, 1)
                                                           : glm::dvec3(1, 1, 1);
    EXPECT_NEAR(glm::length(m.colors[v] - expected), 0.0, 1e-6) << "vertex " << v;
  }
  // Both triangles face +Z as the quad was written.
  for (const glm::uvec3& t : m.triangles) {
    const glm::dvec3 n =
        glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]);
    EXPECT_GT(n.z, 0.0);
  }
}

const char* const kTetraStl =
    "solid tetra\n"
    "facet normal 0 0 -1\n outer loop\n  vertex 0 0 0\n  vertex 0 1 0\n  vertex 1 0 0\n"
    " endloop\nendfacet\n"
    "facet normal 0 -1 0\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 0 1\n"
    " endloop\nendfacet\n"
    "facet normal -1 0 0\n outer loop\n  vertex 0 0 0\n  vertex 0 0 1\n  vertex 0 1 0\n"
    " endloop\nendfacet\n"
    "facet normal 1 1 1\n outer loop\n  vertex 1 0 0\n  vertex 0 1 0\n  vertex 0 0 1\n"
    " endloop\nendfacet\n"
    "endsolid tetra\n";

TEST(AssimpImport, AsciiStlVerticesAreSharedSoTheMeshIsClosed) {
  const phongdiff::test::TempDir dir;
  const Mesh m = importMesh(dir.write("tetra.STL", kTetraStl));
  EXPECT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.triangles.size(), 4u);
  EXPECT_TRUE(m.colors.empty());
  EXPECT_TRUE(test::isClosedAndConsistent(m));
}

TEST(AssimpImport, BinaryStl) {
  // 80-byte header, count, then per facet: normal, 3 vertices (12 floats), attribute.
  std::string bytes(80, ' ');
  const std::uint32_t count = 1;
  bytes.append(reinterpret_cast<const char*>(&count), 4);
  const float facet[12] = {0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 3, 0};
  bytes.append(reinterpret_cast<const char*>(facet), sizeof facet);
  bytes.append(2, '\0');
  const phongdiff::test::TempDir dir;
  const Mesh m = importMesh(dir.write("tri.stl", bytes));
  ASSERT_EQ(m.triangles.size(), 1u);
  ASSERT_EQ(m.positions.size(), 3u);
  const glm::uvec3 t = m.triangles[0];
  const glm::dvec3 n =
      glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]);
  EXPECT_NEAR(n.z, 6.0, 1e-9);  // twice the area 3, facing +Z as written
}

std::string importError(const std::string& path) {
  try {
    importMesh(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(AssimpImport, AssimpErrorIsPrefixedWithTheFile) {
  const phongdiff::test::TempDir dir;
  const std::string stl =
      dir.write("cut.stl", "solid x\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n");
  EXPECT_THAT(importError(stl), StartsWith(stl + ": assimp: "));
  const std::string tiny = dir.write("tiny.stl", "xyz");
  EXPECT_THAT(importError(tiny), StartsWith(tiny + ": assimp: "));
}

TEST(AssimpImport, PlyWithoutEndOfHeaderIsRejectedBeforeAssimp) {
  // Assimp 5.2 would loop forever on this one.
  const phongdiff::test::TempDir dir;
  const std::string path = dir.write("broken.ply", "ply\nformat ascii 1.0\nelement vertex 3\n");
  EXPECT_EQ(importError(path), path + ": expected a PLY header closed by 'end_header'");
  const std::string notPly = dir.write("other.ply", "solid x\n");
  EXPECT_EQ(importError(notPly), notPly + ": line 1: expected the PLY magic 'ply'");
}

TEST(AssimpImport, PlyWithoutFacesIsAnEmptyMeshError) {
  const phongdiff::test::TempDir dir;
  const std::string path =
      dir.write("points.ply",
                "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                "property float z\nend_header\n0 0 0\n");
  EXPECT_THAT(importError(path), StartsWith(path + ": "));
}

}  // namespace
}  // namespace phongdiff::scene
