// Pinned measurements of llvmpipe on our FBO (docs/gl_reference.md, "Probe results"),
// for the software rasterizer to match. Coordinates are GL window coordinates, y up;
// pixel (x, y) has its centre at (x + 0.5, y + 0.5).
#include <cmath>
#include <cstdlib>

#include <gtest/gtest.h>

#include "phongdiff/gl_reference/GlProbe.hpp"

namespace phongdiff::gl_reference {
namespace {

constexpr int kSize = 8;

bool at(const std::vector<bool>& c, int x, int y) {
  return c[static_cast<std::size_t>(y) * kSize + x];
}

// Right triangle with the right angle at (1.5, 1.5), legs along the pixel centres of
// row 1 and column 1, hypotenuse to (6.5, 1.5) and (1.5, 6.5).
TEST(GlProbe, FillRuleOnHorizontalEdges) {
  GlProbe probe;
  // Bottom edge y = 1.5 through the centres of row 1: those pixels are covered.
  for (bool ccw : {true, false}) {
    const glm::dvec2 a(1.5, 1.5), b(6.5, 1.5), c(1.5, 6.5);
    const auto cov = probe.coverage(kSize, kSize, ccw ? std::array{a, b, c} : std::array{a, c, b});
    for (int x = 1; x <= 5; ++x)
      EXPECT_TRUE(at(cov, x, 1)) << "bottom edge, x " << x << " ccw " << ccw;
    EXPECT_FALSE(at(cov, 6, 1)) << "vertex (6.5, 1.5) itself lies on the right end";
    for (int x = 0; x < kSize; ++x) EXPECT_FALSE(at(cov, x, 0));
  }
  // Top edge y = 6.5 through the centres of row 6: those pixels are not covered.
  for (bool ccw : {true, false}) {
    const glm::dvec2 a(1.5, 1.5), b(6.5, 6.5), c(1.5, 6.5);
    const auto cov = probe.coverage(kSize, kSize, ccw ? std::array{a, b, c} : std::array{a, c, b});
    for (int x = 0; x < kSize; ++x) EXPECT_FALSE(at(cov, x, 6)) << "top edge, x " << x;
    for (int x = 1; x <= 4; ++x) EXPECT_TRUE(at(cov, x, 5)) << "row below the top edge, x " << x;
  }
}

TEST(GlProbe, FillRuleOnVerticalEdges) {
  GlProbe probe;
  // Left edge x = 1.5 through the centres of column 1: covered.
  const auto left = probe.coverage(
      kSize, kSize, {glm::dvec2(1.5, 0.1), glm::dvec2(6.5, 6.5), glm::dvec2(1.5, 6.5)});
  for (int y = 0; y <= 5; ++y) EXPECT_TRUE(at(left, 1, y)) << "left edge, y " << y;
  for (int y = 0; y < kSize; ++y) EXPECT_FALSE(at(left, 0, y));
  // Right edge x = 6.5 through the centres of column 6: not covered.
  const auto right = probe.coverage(
      kSize, kSize, {glm::dvec2(6.5, 1.5), glm::dvec2(6.5, 6.5), glm::dvec2(1.2, 4.0)});
  for (int y = 0; y < kSize; ++y) EXPECT_FALSE(at(right, 6, y)) << "right edge, y " << y;
  for (int y = 2; y <= 5; ++y)
    EXPECT_TRUE(at(right, 5, y)) << "column left of the right edge, y " << y;
}

// Two triangles sharing the diagonal of a square: every pixel exactly once.
TEST(GlProbe, SharedDiagonalCoversEachPixelOnce) {
  GlProbe probe;
  const glm::dvec2 a(0.5, 0.5), b(7.5, 0.5), c(7.5, 7.5), d(0.5, 7.5);
  const auto lower = probe.coverage(kSize, kSize, {a, b, c});
  const auto upper = probe.coverage(kSize, kSize, {a, c, d});
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      // The square [0.5, 7.5]^2 holds centres 1..6 in both axes strictly inside, and
      // row 0 / column 0 on its bottom / left edges (included), row 7 / column 7 on its
      // top / right edges (excluded).
      const bool inSquare = x <= 6 && y <= 6 && x >= 0 && y >= 0;
      EXPECT_EQ(int(at(lower, x, y)) + int(at(upper, x, y)), inSquare ? 1 : 0) << x << "," << y;
    }
  }
}

// Vertices are snapped to the nearest 1/256 pixel before the edge test.
TEST(GlProbe, VerticesSnapToNearestSubpixel) {
  GlProbe probe;
  const auto withLeftEdgeAt = [&](double x) {
    return probe.coverage(kSize, kSize,
                          {glm::dvec2(x, 0.1), glm::dvec2(6.5, 6.5), glm::dvec2(x, 6.5)});
  };
  // 1.5 + 1/1024 rounds to 1.5: the centres of column 1 are on the (included) left edge.
  const auto snappedBack = withLeftEdgeAt(1.5 + 1.0 / 1024.0);
  // 1.5 + 3/1024 rounds to 1.5 + 1/256: column 1 is outside.
  const auto snappedOn = withLeftEdgeAt(1.5 + 3.0 / 1024.0);
  for (int y = 1; y <= 5; ++y) {
    EXPECT_TRUE(at(snappedBack, 1, y)) << y;
    EXPECT_FALSE(at(snappedOn, 1, y)) << y;
    EXPECT_TRUE(at(snappedOn, 2, y)) << y;
  }
}

// GLSL leaves pow(0, 0) undefined: llvmpipe gives 0 (C's pow gives 1), which is why
// phongPower handles n == 0 itself.
TEST(GlProbe, PowZeroZeroIsZeroOnLlvmpipe) {
  GlProbe probe;
  const glm::vec4 in(0.0f, 0.0f, 0.0f, 2.0f);
  EXPECT_EQ(probe.evaluate("vec4(pow(uIn.x, uIn.y))", in).x, 0.0f);
  EXPECT_EQ(probe.evaluate("vec4(pow(uIn.w, uIn.x))", in).x, 1.0f);  // 2^0
  EXPECT_EQ(probe.evaluate("vec4(pow(uIn.x, uIn.w))", in).x, 0.0f);  // 0^2
  EXPECT_EQ(probe.evaluate("vec4(phongPower(uIn.x, uIn.y))", in).x, 1.0f);
}

// normalize(vec3(0)) is NaN on llvmpipe; safeNormalize keeps the zero vector.
TEST(GlProbe, NormalizeZeroIsNanSafeNormalizeIsZero) {
  GlProbe probe;
  const glm::vec4 zero(0.0f);
  const glm::vec4 n = probe.evaluate("vec4(normalize(uIn.xyz), 1.0)", zero);
  EXPECT_TRUE(std::isnan(n.x) && std::isnan(n.y) && std::isnan(n.z));
  const glm::vec4 s = probe.evaluate("vec4(safeNormalize(uIn.xyz), 1.0)", zero);
  EXPECT_EQ(s, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  const glm::vec4 unit = probe.evaluate("vec4(safeNormalize(uIn.xyz), 1.0)", glm::vec4(3, 0, 4, 0));
  EXPECT_NEAR(unit.x, 0.6f, 1e-7f);
  EXPECT_NEAR(unit.z, 0.8f, 1e-7f);
}

// softpipe, in a fresh process: it owns the right instead of the left vertical edge,
// and its pow(0, 0) is 1. Exit code 0 when both hold.
[[noreturn]] void probeSoftpipeAndExit() {
  GlProbe probe(GlBackend::Softpipe);
  const auto left = probe.coverage(
      kSize, kSize, {glm::dvec2(1.5, 0.1), glm::dvec2(6.5, 6.5), glm::dvec2(1.5, 6.5)});
  const auto right = probe.coverage(
      kSize, kSize, {glm::dvec2(6.5, 1.5), glm::dvec2(6.5, 6.5), glm::dvec2(1.2, 4.0)});
  bool ok = true;
  for (int y = 2; y <= 5; ++y) ok = ok && !at(left, 1, y) && at(left, 2, y) && at(right, 6, y);
  ok = ok && probe.evaluate("vec4(pow(uIn.x, uIn.y))", glm::vec4(0.0f)).x == 1.0f;
  std::exit(ok ? 0 : 1);
}

TEST(GlProbeDeathTest, SoftpipeOwnsTheRightVerticalEdgeAndPowZeroZeroIsOne) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(probeSoftpipeAndExit(), testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace phongdiff::gl_reference
