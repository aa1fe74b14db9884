// summaryLines(): what `phongdiff compare` and `check` print.
#include "phongdiff/compare/ComparisonSummary.hpp"

#include <gtest/gtest.h>

#include "TestImages.hpp"

namespace phongdiff::compare {
namespace {

using test::filled;

bool contains(const std::string& line, const std::string& part) {
  return line.find(part) != std::string::npos;
}

TEST(ComparisonSummary, HeadlineIsTheLargestErrorAmongPixelsCoveredInBoth) {
  // (0, 0) covered in A only with error 1: the all-pixel maximum, but not the headline.
  core::Image a = filled(4, 2, 0.5f, 0.5f, 0.5f), b = a;
  b.pixel(0, 0)[3] = 0.0f;
  b.pixel(0, 0)[0] = 1.5f;
  b.pixel(1, 0)[1] = 0.75f;  // covered in both: error 0.25 in G
  const std::vector<std::string> lines = summaryLines(compare(a, b));
  ASSERT_GE(lines.size(), 3u);
  EXPECT_TRUE(contains(lines[0], "shading error (7 px covered in both): max 0.25 at (1, 0) G"))
      << lines[0];
  EXPECT_TRUE(contains(lines[1], "coverage: 1 px covered in one image only")) << lines[1];
  EXPECT_TRUE(contains(lines[2], "by cause: coverage 1, visibility n/a")) << lines[2];
  bool all = false;
  for (const std::string& line : lines)
    all |= contains(line, "all pixels (8 px): max 1 at (0, 0) R");
  EXPECT_TRUE(all);
}

TEST(ComparisonSummary, SignedLineGivesTheShareWhereAIsBrighter) {
  core::Image a = filled(4, 1, 0.5f, 0.5f, 0.5f), b = a;
  for (int c = 0; c < 3; ++c) a.pixel(0, 0)[c] = 0.625f;
  a.pixel(1, 0)[0] = 0.75f;
  b.pixel(2, 0)[0] = 0.75f;
  a.pixel(3, 0)[2] = 0.625f;
  const std::vector<std::string> lines = summaryLines(compare(a, b));
  // 3 of 4 differing pixels; mean signed error (3/8 + 1/4 - 1/4 + 1/8) / 12 = 1/24.
  bool found = false;
  for (const std::string& line : lines)
    found |= contains(line, "A brighter in 75% of differing pixels: mean signed error +0.0417");
  EXPECT_TRUE(found);
}

TEST(ComparisonSummary, IdenticalImagesSayItFirstAndHaveNoSignedShare) {
  const core::Image a = filled(12, 12, 0.25f, 0.5f, 0.75f);
  const std::vector<std::string> lines = summaryLines(compare(a, a));
  EXPECT_EQ(lines[0], "identical images (144 px compared)");
  bool none = false;
  for (const std::string& line : lines) none |= line == "signed: no differing pixel";
  EXPECT_TRUE(none);
}

}  // namespace
}  // namespace phongdiff::compare
