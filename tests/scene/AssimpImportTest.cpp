#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <vector>

#include "MeshTopology.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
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
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(AssimpImport, CutAsciiStlNamesItsLastLine) {
  const phongdiff::test::TempDir dir;
  const std::string stl =
      dir.write("cut.stl", "solid x\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n");
  EXPECT_EQ(importError(stl), stl + ": line 5: expected 'vertex' or 'endloop', file ends");
  const std::string tiny = dir.write("tiny.stl", "xyz");
  EXPECT_EQ(importError(tiny), tiny +
                                   ": file has 3 bytes; expected an ASCII STL starting with "
                                   "'solid' or a binary STL of at least 84 bytes");
}

TEST(AssimpImport, PlyWithoutEndOfHeaderIsRejectedBeforeAssimp) {
  // Assimp 5.2 would loop forever on this one.
  const phongdiff::test::TempDir dir;
  const std::string path = dir.write("broken.ply", "ply\nformat ascii 1.0\nelement vertex 3\n");
  EXPECT_EQ(importError(path), path + ": expected a PLY header closed by 'end_header'");
  const std::string notPly = dir.write("other.ply", "solid x\n");
  EXPECT_EQ(importError(notPly), notPly + ": line 1: expected the PLY magic 'ply'");
}

TEST(AssimpImport, PlyEndOfHeaderWithoutALineEndIsRejectedBeforeAssimp) {
  // Found by MeshMutation: assimp 5.2 loops forever when "end_header" is not followed by
  // a line end; blanks before it are fine.
  const phongdiff::test::TempDir dir;
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header";
  const std::string body = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  const std::string glued = dir.write("glued.ply", header + "\x0e" + body);
  EXPECT_EQ(importError(glued), glued + ": expected a line end after 'end_header'");
  const std::string cut = dir.write("cut.ply", header);
  EXPECT_EQ(importError(cut), cut + ": expected a line end after 'end_header'");
  EXPECT_EQ(importMesh(dir.write("blank.ply", header + " \r\n" + body)).triangles.size(), 1u);
}

TEST(AssimpImport, PlyWhoseFirstElementIsNotVertexIsRejectedBeforeAssimp) {
  // Found by MeshMutation: assimp 5.2 allocated gigabytes for this 194-byte file (its
  // first value taken for a size) before failing with bad_alloc.
  const phongdiff::test::TempDir dir;
  const std::string path =
      dir.write("other.ply",
                "ply\nformat ascii 1.0\nelement foo 4\nproperty float x\nproperty float y\n"
                "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                "end_header\n2684354560 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  EXPECT_EQ(importError(path), path + ": line 3: expected the first element to be 'vertex'");
}

TEST(AssimpImport, PlyNamesOtherThanIdentifiersAreRejectedBeforeAssimp) {
  // Found by MeshMutation: assimp 5.2 took "268435456face" for a count and allocated until
  // bad_alloc.
  const phongdiff::test::TempDir dir;
  const std::string path = dir.write(
      "name.ply",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement 268435456face 1\nproperty list uchar int vertex_indices\n"
      "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(importError(path), path +
                                   ": line 7: expected 'element NAME COUNT' with a NAME of "
                                   "letters, digits and _ and 0 <= COUNT < 2^32");
}

TEST(AssimpImport, PlyWithoutFacesIsAnEmptyMeshError) {
  const phongdiff::test::TempDir dir;
  const std::string path =
      dir.write("points.ply",
                "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                "property float z\nend_header\n0 0 0\n");
  EXPECT_THAT(importError(path), StartsWith(path + ": "));
}

// A binary little-endian PLY: vertices of float x y z, faces as a uchar count then int indices.
struct BinaryPly {
  std::vector<float> xyz;
  std::vector<std::vector<std::int32_t>> faces;
  std::vector<std::uint8_t> counts;  // the count written per face; its size if absent

  std::string header(std::size_t vertices, std::size_t faceCount) const {
    return "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(vertices) +
           "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
           std::to_string(faceCount) + "\nproperty list uchar int vertex_indices\nend_header\n";
  }
  std::string bytes() const {
    std::string out = header(xyz.size() / 3, faces.size());
    out.append(reinterpret_cast<const char*>(xyz.data()), xyz.size() * sizeof(float));
    for (std::size_t f = 0; f < faces.size(); ++f) {
      const auto count = f < counts.size() ? counts[f] : static_cast<std::uint8_t>(faces[f].size());
      out.push_back(static_cast<char>(count));
      out.append(reinterpret_cast<const char*>(faces[f].data()),
                 faces[f].size() * sizeof(std::int32_t));
    }
    return out;
  }
};

BinaryPly triangle() {
  BinaryPly ply;
  ply.xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  ply.faces = {{0, 1, 2}};
  return ply;
}

TEST(AssimpImport, BinaryPlyTriangleIsRead) {
  const phongdiff::test::TempDir dir;
  const Mesh m = importMesh(dir.write("t.ply", triangle().bytes()));
  EXPECT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.triangles.size(), 1u);
}

TEST(AssimpImport, BinaryPlyFaceIndexBeyondVerticesIsRefused) {
  // Was a SIGSEGV in assimp's post-processing.
  const phongdiff::test::TempDir dir;
  BinaryPly ply = triangle();
  ply.faces[0][2] = 2000000000;
  const std::string path = dir.write("index.ply", ply.bytes());
  EXPECT_EQ(importError(path),
            path +
                ": face 0: vertex index 2000000000 out of range (expected below the vertex "
                "count 3)");
  ply.faces[0][2] = -5;
  dir.write("index.ply", ply.bytes());
  EXPECT_EQ(importError(path),
            path +
                ": face 0: vertex index 4294967291 out of range (expected below the vertex "
                "count 3)");
}

TEST(AssimpImport, BinaryPlyFaceListCountBeyondTheFileIsRefused) {
  // A count of 255 with 3 indices written: assimp reads past them. Was a SIGSEGV.
  const phongdiff::test::TempDir dir;
  BinaryPly ply = triangle();
  ply.counts = {255};
  const std::string path = dir.write("count.ply", ply.bytes());
  const std::size_t at = ply.bytes().size() - 13;  // the count, before 3 x 4 index bytes
  EXPECT_EQ(importError(path), path + ": byte " + std::to_string(at) +
                                   ": element 'face' 0 has a list of 255 items; expected at "
                                   "most the 12 bytes left in the file");
}

TEST(AssimpImport, BinaryPlyTruncatedBodyIsRefused) {
  // Was a SIGSEGV: the last index and a half cut off.
  const phongdiff::test::TempDir dir;
  std::string bytes = triangle().bytes();
  bytes.resize(bytes.size() - 6);
  const std::string path = dir.write("cut.ply", bytes);
  EXPECT_EQ(importError(path), path + ": byte " + std::to_string(bytes.size() - 7) +
                                   ": element 'face' 0 has a list of 3 items; expected at most "
                                   "the 6 bytes left in the file");
  // Cut inside the vertices: refused from the header, before assimp.
  bytes.resize(triangle().header(3, 1).size() + 20);
  dir.write("cut.ply", bytes);
  EXPECT_EQ(importError(path),
            path +
                ": line 3: element 'vertex' declares 3 instances of at least 12 bytes each; "
                "expected counts that fit the file's 20 bytes after the header");
}

TEST(AssimpImport, BinaryPlyHeaderCountBeyondFileSizeIsRefused) {
  // Was a 30 s hang for 10^8 faces declared in a 226-byte file.
  const phongdiff::test::TempDir dir;
  const BinaryPly ply = triangle();
  std::string bytes = ply.bytes();
  bytes.replace(0, ply.header(3, 1).size(), ply.header(100000000, 1));
  const std::string path = dir.write("many.ply", bytes);
  EXPECT_EQ(importError(path),
            path +
                ": line 3: element 'vertex' declares 100000000 instances of at least 12 "
                "bytes each; expected counts that fit the file's 49 bytes after the header");
}

TEST(AssimpImport, AsciiPlyHeaderCountBeyondFileSizeIsRefused) {
  const phongdiff::test::TempDir dir;
  const std::string path =
      dir.write("many.ply",
                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                "property float z\nelement face 4000000000\nproperty list uchar int "
                "vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(importError(path),
            path +
                ": line 7: element 'face' declares 4000000000 instances of at least 2 bytes "
                "each; expected counts that fit the file's 26 bytes after the header");
}

TEST(AssimpImport, PlyNonFinitePositionIsRefused) {
  const phongdiff::test::TempDir dir;
  BinaryPly ply = triangle();
  ply.xyz[4] = std::numeric_limits<float>::quiet_NaN();
  const std::string path = dir.write("nan.ply", ply.bytes());
  EXPECT_EQ(importError(path), path + ": vertex 1: expected a finite position");
}

TEST(AssimpImport, PlyBeyondTheMemoryBudgetIsRefusedBeforeAssimp) {
  const phongdiff::test::TempDir dir;
  const std::string path = dir.write("t.ply", triangle().bytes());
  // 3 x 288 + 1 x 64 bytes, one more than the limit.
  core::MemoryBudget::setLimit(927);
  const std::string error = importError(path);
  core::MemoryBudget::setLimit(0);
  EXPECT_EQ(error, path +
                       ": needs 928 B for importing 3 vertices and 1 faces, above the memory "
                       "limit of 927 B");
}

TEST(AssimpImport, PlyListCountBeyondItsItemsIsRejectedBeforeAssimp) {
  // Found by MeshMutation: assimp reserves a list's items from its count, so an ASCII face
  // "42949672954 0 1 2 3" made it allocate until bad_alloc.
  const phongdiff::test::TempDir dir;
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n";
  const std::string huge = dir.write("huge.ply", header + "42949672954 0 1 2\n");
  EXPECT_EQ(importError(huge), huge +
                                   ": line 13: element 'face' 0 has a list of 42949672954 "
                                   "items; expected at most 255 for its count type");
  const std::string shy = dir.write("shy.ply", header + "4 0 1 2\n");
  EXPECT_EQ(importError(shy),
            shy +
                ": line 13: element 'face' 0 has a list of 4 items; expected its items on "
                "the line, found 3");
  // Binary, with an int count: 2^30 indices announced, 3 written.
  BinaryPly ply = triangle();
  std::string bytes = ply.bytes();
  const std::size_t at = bytes.find("list uchar int");
  bytes.replace(at, 10, "list int  ");
  const std::size_t count = bytes.size() - 12;  // the face's count, after 3 x 12 vertex bytes
  bytes.replace(count - 1, 1, std::string("\0\0\0\x40", 4));
  const std::string binary = dir.write("binary.ply", bytes);
  EXPECT_EQ(importError(binary),
            binary + ": byte " + std::to_string(count - 1) +
                ": element 'face' 0 has a list of 1073741824 items; expected at most the 12 "
                "bytes left in the file");
}

std::string binaryStl(std::uint32_t declared, std::size_t written) {
  std::string bytes(80, ' ');
  bytes.append(reinterpret_cast<const char*>(&declared), 4);
  const float facet[12] = {0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 3, 0};
  for (std::size_t i = 0; i < written; ++i) {
    bytes.append(reinterpret_cast<const char*>(facet), sizeof facet);
    bytes.append(2, '\0');
  }
  return bytes;
}

TEST(AssimpImport, BinaryStlTriangleCountThatWrapsIsRefused) {
  // 85899346 * 50 + 84 = 88 in 32 bits: assimp takes the 88-byte file as binary.
  const phongdiff::test::TempDir dir;
  const std::string path = dir.write("wrap.stl", binaryStl(85899346, 0) + std::string(4, '\0'));
  EXPECT_EQ(importError(path),
            path +
                ": byte 80: binary STL declares 85899346 triangles, 4294967384 bytes; "
                "expected 84 + 50 x count = the file's 88 bytes");
}

TEST(AssimpImport, BinaryStlCountOtherThanTheFileHoldsIsRefused) {
  const phongdiff::test::TempDir dir;
  const std::string path = dir.write("short.stl", binaryStl(3, 2));
  EXPECT_EQ(importError(path), path +
                                   ": byte 80: binary STL declares 3 triangles, 234 bytes; "
                                   "expected 84 + 50 x count = the file's 184 bytes");
}

TEST(MeshImport, SymlinkLoopIsReportedWithItsErrno) {
  // Was "cannot read: no such file".
  const phongdiff::test::TempDir dir;
  std::filesystem::create_symlink(dir.file("b.obj"), dir.file("a.obj"));
  std::filesystem::create_symlink(dir.file("a.obj"), dir.file("b.obj"));
  EXPECT_EQ(importError(dir.file("a.obj")),
            dir.file("a.obj") + ": cannot read: Too many levels of symbolic links");
  EXPECT_EQ(importError(dir.file("a.ply")),
            dir.file("a.ply") + ": cannot read: No such file or directory");
}

TEST(MeshImport, UnreadableFileIsReportedWithItsErrno) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads any file";
  const phongdiff::test::TempDir dir;
  const std::string path = dir.write("locked.off", "OFF\n0 0 0\n");
  ::chmod(path.c_str(), 0);
  EXPECT_EQ(importError(path), path + ": cannot read: Permission denied");
}

TEST(MeshImport, FifoIsRefusedWithoutWaitingForAWriter) {
  const phongdiff::test::TempDir dir;
  const std::string path = dir.file("pipe.stl");
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  EXPECT_EQ(importError(path), path + ": cannot read: not a regular file");
  // A device would never end.
  std::filesystem::create_symlink("/dev/zero", dir.file("zero.obj"));
  EXPECT_EQ(importError(dir.file("zero.obj")),
            dir.file("zero.obj") + ": cannot read: not a regular file");
}

}  // namespace
}  // namespace phongdiff::scene
