#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/scene/MeshImport.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::scene {
namespace {

using ::testing::HasSubstr;

const char* const kQuadHeader =
    "element vertex 4\n"
    "property float x\nproperty float y\nproperty float z\n"
    "property uchar red\nproperty uchar green\nproperty uchar blue\n"
    "element face 1\n"
    "property list uchar int vertex_indices\n"
    "end_header\n";

// Appends `v` as `n` bytes in the given byte order.
void put(std::string& out, std::uint64_t v, int n, bool bigEndian) {
  for (int k = 0; k < n; ++k) {
    const int shift = 8 * (bigEndian ? n - 1 - k : k);
    out.push_back(static_cast<char>((v >> shift) & 0xff));
  }
}

void putFloat(std::string& out, float f, bool bigEndian) {
  std::uint32_t u = 0;
  std::memcpy(&u, &f, sizeof u);
  put(out, u, 4, bigEndian);
}

std::string binaryQuad(bool bigEndian) {
  std::string out = std::string("ply\nformat ") +
                    (bigEndian ? "binary_big_endian" : "binary_little_endian") + " 1.0\n" +
                    kQuadHeader;
  const float xyz[4][3] = {{0, 0, 0}, {1.5f, 0, 0}, {1.5f, 1, 0}, {0, 1, -2.25f}};
  const std::uint8_t rgb[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 51}, {255, 255, 255}};
  for (int v = 0; v < 4; ++v) {
    for (float c : xyz[v]) putFloat(out, c, bigEndian);
    for (std::uint8_t c : rgb[v]) put(out, c, 1, bigEndian);
  }
  put(out, 4, 1, bigEndian);
  for (int i = 0; i < 4; ++i) put(out, static_cast<std::uint64_t>(i), 4, bigEndian);
  return out;
}

void expectQuad(const Mesh& m) {
  ASSERT_EQ(m.positions.size(), 4u);
  ASSERT_EQ(m.colors.size(), 4u);
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.positions[1], glm::dvec3(1.5, 0, 0));
  EXPECT_EQ(m.positions[3], glm::dvec3(0, 1, -2.25));
  EXPECT_EQ(m.colors[0], glm::dvec3(1, 0, 0));
  EXPECT_EQ(m.colors[1], glm::dvec3(0, 1, 0));
  EXPECT_EQ(m.colors[2], glm::dvec3(0, 0, 0.2));
  EXPECT_EQ(m.colors[3], glm::dvec3(1, 1, 1));
  EXPECT_EQ(m.triangles[0], glm::uvec3(0, 1, 2));
  EXPECT_EQ(m.triangles[1], glm::uvec3(0, 2, 3));
}

std::string error(std::string_view bytes) {
  try {
    parsePly(bytes, "m.ply");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PlyReader, AsciiQuadWithUcharColours) {
  const std::string text = std::string("ply\nformat ascii 1.0\n") + kQuadHeader +
                           "0 0 0 255 0 0\n1.5 0 0 0 255 0\n1.5 1 0 0 0 51\n"
                           "0 1 -2.25 255 255 255\n4 0 1 2 3\n";
  expectQuad(parsePly(text, "m.ply"));
}

TEST(PlyReader, BinaryLittleEndianQuadWithUcharColours) {
  expectQuad(parsePly(binaryQuad(false), "m.ply"));
}

TEST(PlyReader, BinaryBigEndianQuadWithUcharColours) {
  expectQuad(parsePly(binaryQuad(true), "m.ply"));
}

const char* const kTriangle =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\n";

TEST(PlyReader, FloatColoursAreClampedAndUshortDividedByItsMaximum) {
  const Mesh m = parsePly(std::string(kTriangle) +
                              "property float red\nproperty float green\nproperty ushort blue\n"
                              "element face 1\nproperty list uchar uint vertex_index\n"
                              "end_header\n0 0 0 0.5 2 65535\n1 0 0 -1 0.25 0\n"
                              "0 1 0 1 1 13107\n3 0 1 2\n",
                          "m.ply");
  ASSERT_EQ(m.colors.size(), 3u);
  EXPECT_EQ(m.colors[0], glm::dvec3(0.5, 1, 1));
  EXPECT_EQ(m.colors[1], glm::dvec3(0, 0.25, 0));
  EXPECT_EQ(m.colors[2], glm::dvec3(1, 1, 0.2));
  ASSERT_EQ(m.triangles.size(), 1u);  // read from 'vertex_index'
  EXPECT_EQ(m.triangles[0], glm::uvec3(0, 1, 2));
}

TEST(PlyReader, FacesUnderThreeIndicesAndOtherElementsAreSkipped) {
  const Mesh m = parsePly(std::string(kTriangle) +
                              "property int flags\nelement face 2\n"
                              "property list uchar int vertex_indices\nproperty uchar flag\n"
                              "element edge 1\nproperty int vertex1\nproperty int vertex2\n"
                              "end_header\n0 0 0 7\n1 0 0 7\n0 1 0 7\n2 0 1 9\n3 2 1 0 9\n0 1\n",
                          "m.ply");
  EXPECT_TRUE(m.colors.empty());
  ASSERT_EQ(m.triangles.size(), 1u);
  EXPECT_EQ(m.triangles[0], glm::uvec3(2, 1, 0));
}

TEST(PlyReader, UncolouredVerticesAtTheSamePositionAreMerged) {
  // As STL's and as assimp's PLY path did: shared vertices give smooth normals.
  // Two triangles sharing an edge, written with a vertex each (as STL writes them).
  const Mesh m = parsePly(
      "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\n"
      "property float z\nelement face 2\nproperty list uchar int vertex_indices\n"
      "end_header\n0 0 0\n1 0 0\n0 1 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 3 4 5\n",
      "m.ply");
  EXPECT_EQ(m.positions.size(), 4u);
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.triangles[0], glm::uvec3(0, 1, 2));
  EXPECT_EQ(m.triangles[1], glm::uvec3(1, 3, 2));
}

TEST(PlyReader, MissingXIsRefused) {
  EXPECT_EQ(error("ply\nformat ascii 1.0\nelement vertex 1\nproperty float y\nproperty float z\n"
                  "end_header\n0 0\n"),
            "m.ply: line 3: expected vertex properties x, y and z");
}

TEST(PlyReader, FaceIndexBeyondTheVerticesIsRefused) {
  EXPECT_EQ(
      error(std::string(kTriangle) + "element face 2\nproperty list uchar int vertex_indices\n"
                                     "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 3\n"),
      "m.ply: face 1: vertex index 3 out of range (expected below the vertex count 3)");
}

TEST(PlyReader, FloatFaceIndexThatIsNoVertexIsRefused) {
  // 1e30 was cast to int64 unchecked (undefined behaviour, found by UBSan).
  const std::string header = std::string(kTriangle) +
                             "element face 1\nproperty list uchar float vertex_indices\n"
                             "end_header\n0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_EQ(error(header + "3 0 1 1e30\n"),
            "m.ply: face 0: vertex index 1000000000000000019884624838656.000000 out of range "
            "(expected below the vertex count 3)");
  EXPECT_EQ(error(header + "3 0 1 1.5\n"),
            "m.ply: face 0: vertex index 1.500000 out of range (expected below the vertex count "
            "3)");
  EXPECT_EQ(parsePly(header + "3 0 1 2.0\n", "m.ply").triangles.size(), 1u);
}

TEST(PlyReader, UcharColourOutOfRangeOrBadNumberIsRefused) {
  const std::string header = std::string(kTriangle) +
                             "property char red\nproperty char green\nproperty char blue\n"
                             "end_header\n";
  EXPECT_EQ(error(header + "0 0 0 0 0 0\n1 0 0 -1 0 0\n0 1 0 0 0 0\n"),
            "m.ply: vertex 1: expected colour 'red' from 0 to its type's maximum, got -1.000000");
  EXPECT_EQ(error(header + "0 0 0 0 0 0\n1 x 0 0 0 0\n0 1 0 0 0 0\n"),
            "m.ply: line 12: element 'vertex' 1: expected a number for 'y', got 'x'");
  EXPECT_EQ(error(header + "0 0 0 0 0 0\n"),
            "m.ply: line 12: element 'vertex' 1: expected a line of values, file ends");
}

TEST(PlyReader, ListCountBeyondTheFileIsRefused) {
  std::string bytes = binaryQuad(false);
  const std::size_t at = bytes.size() - 17;  // the face's count, before 4 x 4 index bytes
  bytes[at] = static_cast<char>(200);
  EXPECT_EQ(error(bytes), "m.ply: byte " + std::to_string(at) +
                              ": element 'face' 0 has a list of 200 items; expected at most "
                              "the 16 bytes left in the file");
}

// Six vertices in z = 0 zigzagging along x: 0 (0,0) 1 (0,1) 2 (1,0) 3 (1,1) 4 (2,0) 5 (2,1),
// and `strips` lines of element 'tristrips' after the header.
std::string stripPly(int strips, const std::string& body) {
  return "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\n"
         "property float z\nelement tristrips " +
         std::to_string(strips) +
         "\nproperty list int int vertex_indices\nend_header\n"
         "0 0 0\n0 1 0\n1 0 0\n1 1 0\n2 0 0\n2 1 0\n" +
         body;
}

// The strip 0 1 2 3 4 5: (0 1 2), then every other triangle turned back, (2 1 3), so that
// all four face -z as the first does.
void expectZigzag(const Mesh& m) {
  ASSERT_EQ(m.positions.size(), 6u);
  ASSERT_EQ(m.triangles.size(), 4u);
  EXPECT_EQ(m.triangles[0], glm::uvec3(0, 1, 2));
  EXPECT_EQ(m.triangles[1], glm::uvec3(2, 1, 3));
  EXPECT_EQ(m.triangles[2], glm::uvec3(2, 3, 4));
  EXPECT_EQ(m.triangles[3], glm::uvec3(4, 3, 5));
  for (const glm::uvec3& t : m.triangles) {
    const glm::dvec3 a = m.positions[t[0]], b = m.positions[t[1]], c = m.positions[t[2]];
    EXPECT_EQ(glm::cross(b - a, c - a), glm::dvec3(0, 0, -1));  // twice the area 1/2, down
  }
}

TEST(PlyReader, TristripsGiveTrianglesKeepingTheStripsOrientation) {
  expectZigzag(parsePly(stripPly(1, "6 0 1 2 3 4 5\n"), "m.ply"));
}

TEST(PlyReader, MinusOneAndEachTristripInstanceStartANewStrip) {
  // Read on without the restart, 0 1 2 2 1 3 would give (1 2 3), facing +z.
  expectZigzag(parsePly(stripPly(2, "7 0 1 2 -1 2 1 3\n4 2 3 4 5\n"), "m.ply"));
}

TEST(PlyReader, BinaryTristripsAsStanfordWritesThem) {
  // Little endian, int count and int indices, one strip with a restart.
  std::string bytes =
      "ply\nformat binary_little_endian 1.0\nelement vertex 6\nproperty float x\n"
      "property float y\nproperty float z\nelement tristrips 1\n"
      "property list int int vertex_indices\nend_header\n";
  const float xy[6][2] = {{0, 0}, {0, 1}, {1, 0}, {1, 1}, {2, 0}, {2, 1}};
  for (const auto& v : xy) {
    putFloat(bytes, v[0], false);
    putFloat(bytes, v[1], false);
    putFloat(bytes, 0.0f, false);
  }
  const std::int32_t strip[] = {0, 1, 2, 3, -1, 2, 3, 4, 5};
  put(bytes, 9, 4, false);
  for (const std::int32_t i : strip) put(bytes, static_cast<std::uint32_t>(i), 4, false);
  expectZigzag(parsePly(bytes, "m.ply"));
}

TEST(PlyReader, DegenerateStripTrianglesAreDroppedAndCounted) {
  // 0 1 2 2 3: (0 1 2), then (2 1 2) and (2 2 3) repeat a corner; 0 2 4 lies on a line.
  ImportSummary summary;
  const Mesh m = parsePly(stripPly(1, "9 0 1 2 2 3 -1 0 2 4\n"), "m.ply", summary);
  ASSERT_EQ(m.triangles.size(), 1u);
  EXPECT_EQ(m.triangles[0], glm::uvec3(0, 1, 2));
  EXPECT_EQ(summary.degenerate, 3u);
  EXPECT_EQ(summary.polygons, 0u);
}

TEST(PlyReader, TristripIndexOutOfRangeIsRefused) {
  EXPECT_EQ(error(stripPly(2, "3 0 1 2\n3 0 1 6\n")),
            "m.ply: tristrips 1: vertex index 6 out of range (expected below the vertex count 6, "
            "or -1 to restart the strip)");
  EXPECT_EQ(error(stripPly(1, "4 0 1 -2 3\n")),
            "m.ply: tristrips 0: vertex index -2 out of range (expected below the vertex count 6, "
            "or -1 to restart the strip)");
}

TEST(PlyReader, TristripTrianglesCountInTheMemoryBudget) {
  // 6 x 288 bytes for the vertices and 4 x 64 for the triangles the strip can give.
  const phongdiff::test::TempDir dir;
  const std::string path = dir.write("s.ply", stripPly(1, "6 0 1 2 3 4 5\n"));
  core::MemoryBudget::setLimit(1983);
  std::string message;
  try {
    importMesh(path);
  } catch (const core::InputError& e) {
    message = e.what();
  }
  core::MemoryBudget::setLimit(1984);
  const std::size_t triangles = importMesh(path).triangles.size();
  core::MemoryBudget::setLimit(0);
  // Refused one byte below 1984 B, read at 1984 B.
  EXPECT_THAT(message, HasSubstr(path + ": needs 1.9 KiB for importing 6 vertices and 4 faces"));
  EXPECT_EQ(triangles, 4u);
}

}  // namespace
}  // namespace phongdiff::scene
