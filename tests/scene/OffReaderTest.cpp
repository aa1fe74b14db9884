#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/scene/MeshImport.hpp"

namespace phongdiff::scene {
namespace {

using ::testing::HasSubstr;

std::string offError(const std::string& text) {
  try {
    parseOff(text, "t.off");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(OffReader, ReadsVerticesAndFanTriangulatesFaces) {
  const Mesh m = parseOff(
      "OFF\n"
      "# a square and a triangle\n"
      "5 2 0\n"
      "0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
      "\n"
      "2 2 1\n"
      "4 0 1 2 3\n"
      "3 1 4 2 255 0 0\n",  // trailing face colour ignored
      "t.off");
  ASSERT_EQ(m.positions.size(), 5u);
  EXPECT_TRUE(m.colors.empty());
  ASSERT_EQ(m.triangles.size(), 3u);
  EXPECT_EQ(m.triangles[0], glm::uvec3(0, 1, 2));
  EXPECT_EQ(m.triangles[1], glm::uvec3(0, 2, 3));
  EXPECT_EQ(m.triangles[2], glm::uvec3(1, 4, 2));
  EXPECT_EQ(m.positions[4], glm::dvec3(2, 2, 1));
}

TEST(OffReader, CoffIntegerColoursAreOver255AndFloatsAsGiven) {
  const Mesh m = parseOff(
      "COFF 3 1 0\n"
      "0 0 0 255 0 51 255\n"
      "1 0 0 0.5 0.25 1.0 1.0\n"
      "0 1 0 0 0 0 255\n"
      "3 0 1 2\n",
      "t.off");
  ASSERT_EQ(m.colors.size(), 3u);
  EXPECT_NEAR(m.colors[0].r, 1.0, 1e-15);
  EXPECT_NEAR(m.colors[0].b, 0.2, 1e-15);
  EXPECT_EQ(m.colors[1], glm::dvec3(0.5, 0.25, 1.0));
  EXPECT_EQ(m.colors[2], glm::dvec3(0.0));
}

TEST(OffReader, CountsGluedToTheKeywordAreRead) {
  // "OFF8 6 12", after a tab, as some writers put it; the faces carry RGBA colours.
  const Mesh m = parseOff(
      "\t   OFF4 2 5 # counts glued on\n"
      "0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
      "  3  0 1 2  1.000 0.000 0.000 0.75\n"
      "  3  0 2 3  0.300 0.400 0.000 0.75\n",
      "t.off");
  ASSERT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.positions[2], glm::dvec3(1, 1, 0));
  EXPECT_TRUE(m.colors.empty());  // face colours are not vertex colours
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.triangles[0], glm::uvec3(0, 1, 2));
  EXPECT_EQ(m.triangles[1], glm::uvec3(0, 2, 3));
  const Mesh c =
      parseOff("COFF3 1\n0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 0 0 255\n3 0 1 2\n", "t.off");
  ASSERT_EQ(c.colors.size(), 3u);
  EXPECT_NEAR(c.colors[1].g, 1.0, 1e-15);
  EXPECT_EQ(c.colors[1].r, 0.0);
  EXPECT_EQ(c.triangles.size(), 1u);
}

TEST(OffReader, FaceColoursOfEveryFormAreIgnored) {
  // After the k indices: nothing, a colour-map index, RGB or RGBA, integers or decimals.
  const std::string head = "OFF 3 5 0\n0 0 0\n1 0 0\n0 1 0\n";
  const Mesh m = parseOff(head +
                              "3 0 1 2\n3 0 1 2 7\n3 0 1 2 255 0 0\n3 0 1 2 1 0.5 0 1\n"
                              "3 2 1 0 0.25 0.25 0.25\n",
                          "t.off");
  ASSERT_EQ(m.triangles.size(), 5u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(m.triangles[i], glm::uvec3(0, 1, 2)) << i;
  EXPECT_EQ(m.triangles[4], glm::uvec3(2, 1, 0));
  EXPECT_TRUE(m.colors.empty());
}

TEST(OffReader, OnlyDigitsMayFollowTheKeyword) {
  for (const std::string header : {"OFFX 3 1 0", "OFF3x 1 0", "COFFX 3 1 0", "OFF-3 1 0", "OF"})
    EXPECT_EQ(offError(header + "\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
              "t.off: line 1: expected the header 'OFF' or 'COFF', got '" +
                  header.substr(0, header.find(' ')) + "'")
        << header;
}

TEST(OffReader, ErrorsNameTheLine) {
  EXPECT_THAT(offError("PLY\n"), HasSubstr("t.off: line 1: expected the header 'OFF' or 'COFF'"));
  EXPECT_THAT(offError("OFF\nthree 1 0\n"), HasSubstr("t.off: line 2: expected 'vertices faces"));
  EXPECT_THAT(offError("OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n"),
              HasSubstr("t.off: line 4: expected x y z"));
  EXPECT_THAT(offError("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
              HasSubstr("t.off: line 6: vertex index 3 out of range (expected 0..2)"));
  EXPECT_THAT(offError("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n"),
              HasSubstr("t.off: line 6: expected a face 'k i1 .. ik' with k >= 3"));
  EXPECT_THAT(offError("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
              HasSubstr("expected 2 faces, file ends after 1"));
  EXPECT_THAT(offError("COFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
              HasSubstr("t.off: line 3: expected x y z r g b [a]"));
  EXPECT_THAT(offError("OFF\n1 0 0\n0 nan 0\n"),
              HasSubstr("t.off: line 3: expected a finite number"));
  EXPECT_THAT(offError("OFF\n1 0 0\n0 0 0 300 0 0\n"), HasSubstr("t.off: line 3: expected colour"));
}

TEST(OffReader, HeaderCountBeyondFileSizeIsRefused) {
  // 60 bytes claiming 2^28 vertices: reserved 6 GiB from the header and failed with bad_alloc.
  std::string text = "OFF\n268435456 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  text.append(60 - text.size(), '\n');
  ASSERT_EQ(text.size(), 60u);
  EXPECT_EQ(offError(text),
            "t.off: line 2: header declares 268435456 vertices and 1 faces, at least 1610612744 "
            "bytes; expected counts that fit the file's 60 bytes (a vertex line takes at least 6, "
            "a face line 8)");
  EXPECT_EQ(offError("OFF 3 1 0\n0 0 0\n"),
            "t.off: line 1: header declares 3 vertices and 1 faces, at least 26 bytes; expected "
            "counts that fit the file's 16 bytes (a vertex line takes at least 6, a face line 8)");
}

TEST(OffReader, HeaderCountAboveTheLimitNamesTheLimit) {
  EXPECT_EQ(offError("OFF\n268435457 0 0\n"),
            "t.off: line 2: header declares 268435457 vertices, expected at most 268435456 "
            "vertices");
  EXPECT_EQ(offError("OFF\n3 9999999999 0\n"),
            "t.off: line 2: header declares 9999999999 faces, expected at most 268435456 faces");
}

TEST(OffReader, FaceCountBeyondItsLineIsRefused) {
  const std::string head = "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_EQ(offError(head + "2000000000 0 1 2\n"),
            "t.off: line 5: expected a face 'k i1 .. ik' with k >= 3");
  EXPECT_EQ(offError(head + "4 0 1 2\n"),
            "t.off: line 5: expected a face 'k i1 .. ik' with k >= 3");
  EXPECT_EQ(parseOff(head + "3 0 1 2\n", "t.off").triangles.size(), 1u);
}

TEST(OffReader, MeshBeyondTheMemoryBudgetIsRefusedBeforeReading) {
  core::MemoryBudget::setLimit(200);
  const std::string error = offError("OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  core::MemoryBudget::setLimit(0);
  // 3 x 72 + 1 x 12 bytes.
  EXPECT_EQ(error,
            "t.off: line 1: needs 228 B for the mesh (3 vertices, 1 faces), above the memory "
            "limit of 200 B");
}

}  // namespace
}  // namespace phongdiff::scene
