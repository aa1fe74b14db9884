#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/scene/MeshImport.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::scene {
namespace {

using ::testing::HasSubstr;

// The message of the InputError that parseObj throws for `text` ("" when none).
std::string objError(const std::string& text) {
  try {
    parseObj(text, "t.obj");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ObjReader, ReadsPositionsColoursAndTriangles) {
  const Mesh m = parseObj(
      "# a comment\n"
      "v 0 0 0 1 0 0\n"
      "v 1 0 0 0 1 0\n"
      "v 0 1 0 0 0 1   # trailing comment\n"
      "f 1 2 3\n",
      "t.obj");
  ASSERT_EQ(m.positions.size(), 3u);
  ASSERT_EQ(m.colors.size(), 3u);
  ASSERT_EQ(m.triangles.size(), 1u);
  EXPECT_EQ(m.positions[1], glm::dvec3(1, 0, 0));
  EXPECT_EQ(m.colors[2], glm::dvec3(0, 0, 1));
  EXPECT_EQ(m.triangles[0], glm::uvec3(0, 1, 2));
}

TEST(ObjReader, NoColoursGivesEmptyColoursAndMixedGivesWhite) {
  EXPECT_TRUE(parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "t.obj").colors.empty());
  const Mesh m = parseObj("v 0 0 0\nv 1 0 0 0.5 0.5 0.5\nv 0 1 0\nf 1 2 3\n", "t.obj");
  ASSERT_EQ(m.colors.size(), 3u);
  EXPECT_EQ(m.colors[0], glm::dvec3(1.0));
  EXPECT_EQ(m.colors[1], glm::dvec3(0.5));
  EXPECT_EQ(m.colors[2], glm::dvec3(1.0));
}

TEST(ObjReader, PolygonsAreFanTriangulated) {
  const Mesh m = parseObj("v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nf 1 2 3 4 5\n", "t.obj");
  ASSERT_EQ(m.triangles.size(), 3u);
  EXPECT_EQ(m.triangles[0], glm::uvec3(0, 1, 2));
  EXPECT_EQ(m.triangles[1], glm::uvec3(0, 2, 3));
  EXPECT_EQ(m.triangles[2], glm::uvec3(0, 3, 4));
}

TEST(ObjReader, NegativeIndicesCountBackFromTheLastVertexSoFar) {
  const Mesh m = parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nf -4 -1 -2\n", "t.obj");
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.triangles[0], glm::uvec3(0, 1, 2));
  EXPECT_EQ(m.triangles[1], glm::uvec3(0, 3, 2));
}

TEST(ObjReader, CornerFormsWithTextureAndNormalIndicesUseTheVertexIndex) {
  const Mesh m = parseObj(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\no thing\ng group\ns 1\nusemtl red\n"
      "f 1/1 2/1/1 3//1\n"
      "f 3/1/1 2//1 1\n",
      "t.obj");
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.triangles[0], glm::uvec3(0, 1, 2));
  EXPECT_EQ(m.triangles[1], glm::uvec3(2, 1, 0));
  EXPECT_EQ(m.positions.size(), 3u);
}

TEST(ObjReader, WindowsLineEndingsAndTabsAreAccepted) {
  const Mesh m = parseObj("v\t0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n", "t.obj");
  EXPECT_EQ(m.triangles.size(), 1u);
}

TEST(ObjReader, WrongNumberOfVertexValuesNamesTheLine) {
  const std::string expected =
      ": expected 3 (x y z), 4 (x y z w) or 6 (x y z r g b) numbers after 'v'";
  EXPECT_EQ(objError("v 0 0 0\n\nv 1 2\n"), "t.obj: line 3" + expected);
  EXPECT_EQ(objError("v 0 0 0 1 1\n"), "t.obj: line 1" + expected);
  EXPECT_EQ(objError("v 0 0 0 1 1 1 1\n"), "t.obj: line 1" + expected);
}

TEST(ObjReader, VertexWeightIsReadAndIgnored) {
  // w weighs the control points of rational curves and surfaces; a polygon has no use for it.
  const Mesh m = parseObj("v 0 2 2 0.1\nv 0 0 2 7\nv 2 0 2 1\nf 1 2 3\n", "t.obj");
  ASSERT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.positions[0], glm::dvec3(0, 2, 2));
  EXPECT_EQ(m.positions[1], glm::dvec3(0, 0, 2));
  EXPECT_EQ(m.positions[2], glm::dvec3(2, 0, 2));
  EXPECT_TRUE(m.colors.empty());  // four numbers are not a colour
  ASSERT_EQ(m.triangles.size(), 1u);
  EXPECT_EQ(m.triangles[0], glm::uvec3(0, 1, 2));
  EXPECT_THAT(objError("v 0 0 0 x\n"), HasSubstr("t.obj: line 1: expected a finite number"));
}

TEST(ObjReader, CornersWithEmptyTextureOrNormalPartsUseTheVertexIndex) {
  ImportSummary summary;
  const Mesh m = parseObj(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
      "f 1// 2// 3//\n"
      "f 2/2/ 4/4/ 3/3/\n"
      "f 3/ 2/ 4//1\n",
      "t.obj", summary);
  ASSERT_EQ(m.triangles.size(), 3u);
  EXPECT_EQ(m.triangles[0], glm::uvec3(0, 1, 2));
  EXPECT_EQ(m.triangles[1], glm::uvec3(1, 3, 2));
  EXPECT_EQ(m.triangles[2], glm::uvec3(2, 1, 3));
  EXPECT_TRUE(summary.empty());
}

TEST(ObjReader, CornersWithoutAVertexIndexOrWithNonIntegerPartsAreRefused) {
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  for (const std::string corner : {"/2", "//3", "1/x", "1//x", "1/2/x", "1/2/3/4", "1///", "x//"})
    EXPECT_EQ(objError(v + "f 1 2 " + corner + "\n"),
              "t.obj: line 4: expected a face corner i, i/t, i/t/n or i//n (integers; t and n may "
              "be left empty, as in 1// or 2/2/), got '" +
                  corner + "'")
        << corner;
}

TEST(ObjReader, FacesOfOneOrTwoCornersAreDroppedAsDegenerate) {
  // Some files hold such faces ("f 1// 2//") beside their triangles.
  ImportSummary summary;
  const Mesh m =
      parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1// 2//\nf 3\nf 1// 2// 3//\n", "t.obj", summary);
  ASSERT_EQ(m.triangles.size(), 1u);
  EXPECT_EQ(m.triangles[0], glm::uvec3(0, 1, 2));
  EXPECT_EQ(summary.degenerate, 2u);
  EXPECT_EQ(objError("v 0 0 0\nf   # no corners\n"),
            "t.obj: line 2: expected face corners after 'f'");
}

TEST(ObjReader, BackslashAtTheEndOfALineContinuesTheStatement) {
  // As some exporters write long faces: CRLF, the '\' after a blank.
  const Mesh m = parseObj(
      "v 0 0 0\nv 1 \\\n 0 0\r\n"
      "v 1 1 0\nv 0 1 0 \\   \t\r\n"
      "\n"                             // a continued line may be blank
      "f 1/1/1 2/2/2 \\\r\n3/3/3\\\n"  // a '\' glued to a corner is a blank too
      "4 # the end of the face\n"
      "f 1 3 \\",  // the last line goes on with nothing
      "t.obj");
  ASSERT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.positions[1], glm::dvec3(1, 0, 0));
  EXPECT_EQ(m.positions[3], glm::dvec3(0, 1, 0));
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.triangles[0], glm::uvec3(0, 1, 2));  // the quad 1 2 3 4, fanned
  EXPECT_EQ(m.triangles[1], glm::uvec3(0, 2, 3));
}

TEST(ObjReader, BackslashElsewhereOrInACommentDoesNotContinue) {
  const Mesh m =
      parseObj("mtllib a\\b.mtl\nv 0 0 0 # ends with \\\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "t.obj");
  EXPECT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.triangles.size(), 1u);
}

TEST(ObjReader, FaultInAContinuedStatementNamesTheLineWhereItStarts) {
  EXPECT_EQ(objError("v 0 0 0\nv 1 \\\n 2 \\\n x\nv 0 1 0\n"),
            "t.obj: line 2: expected a finite number after 'v', got 'x'");
  EXPECT_THAT(objError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 \\\n2 \\\n4\nf 1 2 5\n"),
              HasSubstr("t.obj: line 4: vertex index 4 out of range"));
  // After a continued statement the lines are counted on.
  EXPECT_THAT(objError("v 0 0 0\nv 1 \\\n0 0\nv 0 1 0\nf 1 2 5\n"),
              HasSubstr("t.obj: line 5: vertex index 5 out of range"));
}

TEST(ObjReader, NonNumbersAndNonFiniteValuesNameTheLine) {
  EXPECT_THAT(objError("v 0 0 0\nv 1 x 0\n"), HasSubstr("t.obj: line 2: expected a finite number"));
  EXPECT_THAT(objError("v 0 nan 0\n"), HasSubstr("t.obj: line 1: expected a finite number"));
  EXPECT_THAT(objError("v 0 inf 0\n"), HasSubstr("t.obj: line 1: expected a finite number"));
  EXPECT_THAT(objError("v 0 1e999 0\n"), HasSubstr("t.obj: line 1: expected a finite number"));
}

TEST(ObjReader, ColourOutsideUnitRangeNamesTheLine) {
  EXPECT_THAT(objError("v 0 0 0 255 0 0\n"), HasSubstr("t.obj: line 1: expected vertex colour"));
}

TEST(ObjReader, IndexOutOfRangeNamesTheLine) {
  EXPECT_THAT(objError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"),
              HasSubstr("t.obj: line 4: vertex index 4 out of range"));
  EXPECT_THAT(objError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"),
              HasSubstr("t.obj: line 4: vertex index 0 out of range"));
  EXPECT_THAT(objError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 1 2\n"),
              HasSubstr("t.obj: line 4: vertex index -4 out of range"));
  // A face may not refer to a vertex defined after it.
  EXPECT_THAT(objError("v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n"),
              HasSubstr("t.obj: line 3: vertex index 3 out of range"));
}

TEST(ObjReader, MalformedFacesNameTheLine) {
  EXPECT_THAT(objError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf /1 2 3\n"),
              HasSubstr("t.obj: line 4: expected a face corner"));
  EXPECT_THAT(objError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 a\n"),
              HasSubstr("t.obj: line 4: expected a face corner"));
  EXPECT_THAT(objError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/x/1 2 3\n"),
              HasSubstr("t.obj: line 4: expected a face corner"));
}

TEST(ObjReader, ImportMeshDispatchesOnCaseInsensitiveExtension) {
  const phongdiff::test::TempDir dir;
  const std::string path = dir.write("Tri.OBJ", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(importMesh(path).triangles.size(), 1u);
}

TEST(ObjReader, FileErrorsNameThePath) {
  const phongdiff::test::TempDir dir;
  const std::string bad = dir.write("bad.obj", "v 0 0 0\nv 1 0\n");
  try {
    importMesh(bad);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(
        std::string(e.what()),
        bad + ": line 2: expected 3 (x y z), 4 (x y z w) or 6 (x y z r g b) numbers after 'v'");
  }
  const std::string empty = dir.write("empty.obj", "v 0 0 0\n");
  EXPECT_THROW(
      {
        try {
          importMesh(empty);
        } catch (const core::InputError& e) {
          EXPECT_THAT(e.what(), HasSubstr(empty + ": expected at least one triangle"));
          throw;
        }
      },
      core::InputError);
  EXPECT_THROW(
      {
        try {
          importMesh(dir.file("missing.obj"));
        } catch (const core::InputError& e) {
          EXPECT_THAT(e.what(), HasSubstr("missing.obj: cannot read"));
          throw;
        }
      },
      core::InputError);
}

TEST(ObjReader, UnknownExtensionIsAnInputError) {
  const phongdiff::test::TempDir dir;
  const std::string path = dir.write("mesh.xyz", "1 2 3\n");
  try {
    importMesh(path);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path + ": unknown mesh format '.xyz'"));
  }
}

TEST(ObjReader, H3LoadsWithColoursAndItsTopology) {
  const std::string path = std::string(PHONGDIFF_SHARED_DATA) + "/h3/h3.obj";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present";
  const auto start = std::chrono::steady_clock::now();
  const Mesh m = importMesh(path);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(m.positions.size(), 4998u);
  EXPECT_EQ(m.colors.size(), 4998u);
  EXPECT_EQ(m.triangles.size(), 9999u);
  EXPECT_EQ(m.triangles[0], glm::uvec3(0, 1, 2));  // "f 1 2 3", indices kept as in the file
  EXPECT_NEAR(m.positions[0].x, -1204.78918, 1e-9);
  EXPECT_NEAR(m.colors[0].r, 0.741176486, 1e-12);
  RecordProperty("h3_load_ms", std::to_string(ms));  // reported, not asserted
}

TEST(ObjReader, MeshBeyondTheMemoryBudgetIsRefusedBeforeReading) {
  const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";  // 32 bytes
  core::MemoryBudget::setLimit(927);
  std::string error;
  try {
    parseObj(text, "t.obj");
  } catch (const core::InputError& e) {
    error = e.what();
  }
  core::MemoryBudget::setLimit(928);  // 32 x 29 bytes fit
  EXPECT_EQ(parseObj(text, "t.obj").triangles.size(), 1u);
  core::MemoryBudget::setLimit(0);
  EXPECT_EQ(error,
            "t.obj: needs 928 B for the mesh of a 32-byte OBJ (at most 29 bytes per byte of "
            "file), above the memory limit of 927 B");
}

}  // namespace
}  // namespace phongdiff::scene
