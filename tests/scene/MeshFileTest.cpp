#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/scene/MeshImport.hpp"
#include "phongdiff/scene/SceneLoader.hpp"
#include "phongdiff/scene/TextEncoding.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::scene {
namespace {

using ::testing::HasSubstr;

// `text` (ASCII) as UTF-16 with its byte-order mark.
std::string utf16(const std::string& text, bool bigEndian) {
  std::string out = bigEndian ? "\xFE\xFF" : "\xFF\xFE";
  for (const char c : text) {
    out.push_back(bigEndian ? '\0' : c);
    out.push_back(bigEndian ? c : '\0');
  }
  return out;
}

std::string crlf(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '\n') out.push_back('\r');
    out.push_back(c);
  }
  return out;
}

std::string withoutFinalNewline(std::string text) {
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

// One quad (two triangles) in every text format.
const std::pair<const char*, std::string> kQuads[] = {
    {"obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"},
    {"off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"},
    {"ply",
     "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
     "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
     "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"},
    {"stl",
     "solid quad\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\n"
     "endloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 1 0\n"
     "vertex 0 1 0\nendloop\nendfacet\nendsolid quad\n"},
};

TEST(MeshFile, EveryTextFormatReadsInEveryEncoding) {
  const test::TempDir dir;
  for (const auto& [ext, text] : kQuads) {
    const std::pair<const char*, std::string> variants[] = {
        {"utf8", text},
        {"bom", "\xEF\xBB\xBF" + text},
        {"utf16le", utf16(text, false)},
        {"utf16be", utf16(text, true)},
        {"crlf", crlf(text)},
        {"utf16crlf", utf16(crlf(text), false)},
        {"nofinal", withoutFinalNewline(text)},
    };
    for (const auto& [name, bytes] : variants) {
      const std::string path = dir.write(std::string(name) + "." + ext, bytes);
      try {
        const Mesh m = importMesh(path);
        EXPECT_EQ(m.triangles.size(), 2u) << path;
        EXPECT_EQ(m.positions.size(), 4u) << path;
      } catch (const core::InputError& e) {
        ADD_FAILURE() << e.what();
      }
    }
  }
}

TEST(MeshFile, SceneFileReadsInUtf16AndWithByteOrderMark) {
  const test::TempDir dir;
  const std::string scene =
      R"({"mesh": {"primitive": "cube"}, "material": {"ka": 0.1, "kd": 0.5, "ks": 0.5, "n": 4},)"
      "\n"
      R"("image": {"width": 32, "height": 32}})";
  for (const std::string& bytes :
       {utf16(crlf(scene), false), utf16(scene, true), "\xEF\xBB\xBF" + scene}) {
    const std::string path = dir.write("s.json", bytes);
    EXPECT_EQ(loadScene(path).triangleCount(), 12u);
  }
}

TEST(MeshFile, Utf16OddByteCountIsRefusedAtItsLastByte) {
  EXPECT_THROW(decodeText(std::string("\xFF\xFE"
                                      "a\0b",
                                      5),
                          "x.obj"),
               core::InputError);
  try {
    decodeText(std::string("\xFF\xFE"
                           "a\0b",
                           5),
               "x.obj");
  } catch (const core::InputError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("x.obj: byte 4: expected UTF-16"));
  }
}

TEST(MeshFile, EmptySolidBesideARealOneIsSkipped) {
  const test::TempDir dir;
  const std::string path = dir.write("two.stl", "solid empty\nendsolid empty\n" + kQuads[3].second);
  const MeshFile f = readMeshFile(path);
  ASSERT_EQ(f.parts.size(), 1u);
  EXPECT_EQ(f.parts[0].mesh.triangles.size(), 2u);
}

TEST(MeshFile, PointsAndLinesAreCountedBesideTriangles) {
  const test::TempDir dir;
  const MeshFile f =
      readMeshFile(dir.write("pl.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nl 1 2\nl 2 3\np 1\n"));
  EXPECT_EQ(f.summary.lines, 2u);
  EXPECT_EQ(f.summary.points, 1u);
  EXPECT_THAT(f.summary.describe(), ::testing::Contains("1 point and 2 lines ignored"));
  const MeshFile ply = readMeshFile(dir.write(
      "pl.ply",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 3\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n2 0 1\n1 2\n"));
  EXPECT_EQ(ply.summary.lines, 1u);
  EXPECT_EQ(ply.summary.points, 1u);
}

TEST(MeshFile, FileOfOnlyPointsAndLinesIsRefused) {
  const test::TempDir dir;
  const std::string path = dir.write("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\np 1\n");
  try {
    readMeshFile(path);
    FAIL() << "accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": expected at least one triangle, found none");
  }
}

TEST(MeshFile, ExtensionIsRecognisedInAnyCase) {
  EXPECT_TRUE(isMeshFile("a/B.OBJ"));
  EXPECT_TRUE(isMeshFile("x.Glb"));
  EXPECT_TRUE(isMeshFile("x.gltf"));
  EXPECT_FALSE(isMeshFile("x.json"));
  EXPECT_FALSE(isMeshFile("obj"));
}

}  // namespace
}  // namespace phongdiff::scene
