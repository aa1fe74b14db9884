// The eight-lane vertex transform against the scalar reference transformVertices, vertex by
// vertex and field by field (floats by their bits, except NaN payloads where the clip position
// is not finite: see sameFloat; codes and snapped y exactly): real view and projection
// matrices, random and adversarial matrices and positions (NaN, infinity, -0, w = 0 and w < 0,
// huge and subnormal values, snapping ties, snapped y past int32), and every tail length. Each
// test counts that its inputs reached the cases it is there for.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "VertexTransform.hpp"
#include "phongdiff/software/SimdKernel.hpp"

namespace phongdiff::software {
namespace {

constexpr std::uint32_t kNotFinite = 1u << 31;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// Equal bits, or, where a clip coordinate is NaN or infinite, both NaN. There two NaNs can meet
// in one operation (an input's and the default -NaN of inf - inf or 0 * inf); x86 returns the
// first operand's, and the compiler orders a commutative operation's operands either way in the
// scalar code, so which comes out is not part of what the lanes promise (such a vertex's code is
// the not-finite code, and its window position is not used). With a finite clip position at most
// one NaN enters any operation: every bit must match.
bool sameFloat(float a, float b, bool finiteClip) {
  return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b) ||
         (!finiteClip && std::isnan(a) && std::isnan(b));
}

struct Counts {
  std::size_t vertices = 0, notFinite = 0, outside = 0, wZero = 0, wNegative = 0, nanWindow = 0,
              nanWindowFiniteClip = 0, snapBeyondInt32 = 0;
};

// Both kernels on the same input; every field compared. Returns the number of mismatches (the
// first few are reported) and adds to counts what the input exercised.
std::size_t compare(const glm::mat4& mvp, const std::vector<glm::vec3>& positions, int width,
                    int height, Counts& counts) {
  const std::size_t n = positions.size();
  std::vector<ScreenVertex<float>> screen(n), screenAvx2(n);
  std::vector<std::uint32_t> code(n), codeAvx2(n);
  std::vector<std::int32_t> fixedY(n), fixedYAvx2(n);
  transformVertices(mvp, positions.data(), n, width, height, kNotFinite, screen.data(), code.data(),
                    fixedY.data());
  transformVerticesAvx2(mvp, positions.data(), n, width, height, kNotFinite, screenAvx2.data(),
                        codeAvx2.data(), fixedYAvx2.data());
  std::size_t bad = 0;
  for (std::size_t v = 0; v < n; ++v) {
    const ScreenVertex<float>& s = screen[v];
    const ScreenVertex<float>& a = screenAvx2[v];
    const float fs[4] = {s.window.x, s.window.y, s.window.z, s.iw};
    const float fa[4] = {a.window.x, a.window.y, a.window.z, a.iw};
    bool same = code[v] == codeAvx2[v] && fixedY[v] == fixedYAvx2[v];
    for (int i = 0; i < 4; ++i) same = same && sameFloat(fs[i], fa[i], code[v] != kNotFinite);
    if (!same && ++bad <= 5) {
      ADD_FAILURE() << "vertex " << v << " of " << n << " (" << positions[v].x << ", "
                    << positions[v].y << ", " << positions[v].z << ") " << width << "x" << height
                    << ": code " << code[v] << " vs " << codeAvx2[v] << ", fixedY " << fixedY[v]
                    << " vs " << fixedYAvx2[v] << ", window " << fs[0] << " " << fs[1] << " "
                    << fs[2] << " vs " << fa[0] << " " << fa[1] << " " << fa[2] << ", iw " << fs[3]
                    << " vs " << fa[3];
    }
    ++counts.vertices;
    counts.notFinite += code[v] == kNotFinite;
    counts.outside += code[v] != 0 && code[v] != kNotFinite;
    const float w = 1.0f / s.iw;
    counts.wZero += std::isinf(s.iw);
    counts.wNegative += w < 0.0f;
    counts.nanWindow += std::isnan(s.window.y);
    counts.nanWindowFiniteClip += std::isnan(s.window.y) && code[v] != kNotFinite;
    counts.snapBeyondInt32 += std::fabs((s.window.y - 0.5f) * 256.0f) >= 2147483648.0f;
  }
  return bad;
}

// A float of any exponent: sign, significand and exponent in [lo, hi] uniformly.
float anyMagnitude(std::mt19937& rng, int lo, int hi) {
  std::uniform_real_distribution<float> significand(1.0f, 2.0f);
  const float s = std::ldexp(significand(rng), std::uniform_int_distribution<int>(lo, hi)(rng));
  return rng() & 1 ? -s : s;
}

// What adversarial inputs are drawn from: the special values, numbers of every exponent and
// random bit patterns (NaNs with every payload among them).
float adversarial(std::mt19937& rng) {
  static constexpr float kSpecial[] = {0.0f,
                                       -0.0f,
                                       1.0f,
                                       -1.0f,
                                       0.5f,
                                       kInf,
                                       -kInf,
                                       kNaN,
                                       -kNaN,
                                       std::numeric_limits<float>::max(),
                                       -std::numeric_limits<float>::max(),
                                       std::numeric_limits<float>::min(),
                                       std::numeric_limits<float>::denorm_min(),
                                       -std::numeric_limits<float>::denorm_min(),
                                       1e20f,
                                       -1e20f,
                                       1e-20f};
  switch (rng() % 4) {
    case 0:
      return kSpecial[rng() % std::size(kSpecial)];
    case 1:
      return anyMagnitude(rng, -140, 127);
    case 2:
      return std::bit_cast<float>(static_cast<std::uint32_t>(rng()));
    default:
      return anyMagnitude(rng, -4, 4);
  }
}

const int kSizes[][2] = {{1, 1},       {2, 2},       {64, 48},  {640, 480},
                         {1920, 1080}, {4096, 4096}, {16384, 3}};

TEST(VertexTransformAvx2, ScalarReferenceGivesTheWorkedOutValues) {
  // Identity on a 100 x 50 framebuffer: the origin lands in the centre, (1, 1) in the far
  // corner; w = -1 puts the vertex outside the four w planes, x > w outside the right plane.
  const glm::vec3 p[3] = {{0.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 0.0f}, {2.0f, 0.0f, 0.0f}};
  glm::mat4 m(1.0f);
  ScreenVertex<float> s[3];
  std::uint32_t code[3];
  std::int32_t fixedY[3];
  transformVertices(m, p, 3, 100, 50, kNotFinite, s, code, fixedY);
  EXPECT_EQ(s[0].window.x, 50.0f);
  EXPECT_EQ(s[0].window.y, 25.0f);
  EXPECT_EQ(s[0].window.z, 0.5f);
  EXPECT_EQ(s[0].iw, 1.0f);
  EXPECT_EQ(code[0], 0u);
  EXPECT_EQ(fixedY[0], (25 * 256) - 128);
  EXPECT_EQ(s[1].window.x, 100.0f);
  EXPECT_EQ(s[1].y(), 50.0f);
  EXPECT_EQ(code[1], 0u);  // on the planes is inside
  EXPECT_EQ(code[2], 1u);  // w - x < 0
  m[3][3] = -1.0f;         // w = -1
  transformVertices(m, p, 1, 100, 50, kNotFinite, s, code, fixedY);
  EXPECT_EQ(code[0], 0x3fu);  // every plane distance is -1
  EXPECT_EQ(s[0].iw, -1.0f);
  const glm::vec3 nan(kNaN, 0.0f, 0.0f);
  transformVertices(glm::mat4(1.0f), &nan, 1, 100, 50, kNotFinite, s, code, fixedY);
  EXPECT_EQ(code[0], kNotFinite);
}

TEST(VertexTransformAvx2, MatchesScalarTransformBitForBit) {
  if (!avx2Supported()) GTEST_SKIP() << "no AVX2 on this CPU";
  std::mt19937 rng(20261218);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  Counts counts;
  std::size_t bad = 0;
  // Real cameras round meshes: view from a random eye, a perspective with random field and
  // near/far, a model transform; positions in and around the view (some behind the eye).
  for (int scene = 0; scene < 48; ++scene) {
    const glm::vec3 eye(8.0f * unit(rng), 8.0f * unit(rng), 8.0f * unit(rng) + 10.0f);
    const glm::mat4 view =
        glm::lookAt(eye, glm::vec3(unit(rng), unit(rng), unit(rng)), glm::vec3(0, 1, 0));
    const float fovy = glm::radians(20.0f + 100.0f * (unit(rng) + 1.0f) * 0.5f);
    const float nearPlane = std::ldexp(1.0f, std::uniform_int_distribution<int>(-8, 0)(rng));
    const glm::mat4 projection = glm::perspective(fovy, 0.5f + (unit(rng) + 1.0f), nearPlane,
                                                  nearPlane * (10.0f + 1000.0f * (unit(rng) + 1)));
    glm::mat4 model = glm::rotate(glm::mat4(1.0f), 3.0f * unit(rng),
                                  glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng))));
    model = glm::scale(model, glm::vec3(std::exp(2.0f * unit(rng))));
    const glm::mat4 mvp = projection * view * model;
    const float extent = std::ldexp(1.0f, std::uniform_int_distribution<int>(-2, 6)(rng));
    std::vector<glm::vec3> positions(50000 + scene);  // every tail length
    for (glm::vec3& p : positions) p = extent * glm::vec3(unit(rng), unit(rng), unit(rng));
    const auto& size = kSizes[scene % std::size(kSizes)];
    bad += compare(mvp, positions, size[0], size[1], counts);
  }
  // Random matrices of any scale on positions of any scale.
  for (int scene = 0; scene < 32; ++scene) {
    glm::mat4 mvp;
    const int scaleExponent = std::uniform_int_distribution<int>(-20, 20)(rng);
    for (int j = 0; j < 4; ++j)
      for (int r = 0; r < 4; ++r) mvp[j][r] = std::ldexp(unit(rng), scaleExponent);
    std::vector<glm::vec3> positions(30000 + scene);
    for (glm::vec3& p : positions)
      p = glm::vec3(anyMagnitude(rng, -30, 30), anyMagnitude(rng, -30, 30),
                    anyMagnitude(rng, -30, 30));
    const auto& size = kSizes[scene % std::size(kSizes)];
    bad += compare(mvp, positions, size[0], size[1], counts);
  }
  EXPECT_EQ(bad, 0u);
  EXPECT_GT(counts.vertices, 3000000u);
  EXPECT_GT(counts.outside, counts.vertices / 20);
  EXPECT_GT(counts.wNegative, 1000u);
  EXPECT_LT(counts.outside, counts.vertices);
  EXPECT_GT(counts.snapBeyondInt32, 10u);  // near w = 0
}

TEST(VertexTransformAvx2, MatchesScalarOnAdversarialValues) {
  if (!avx2Supported()) GTEST_SKIP() << "no AVX2 on this CPU";
  std::mt19937 rng(7);
  Counts counts;
  std::size_t bad = 0;
  for (int scene = 0; scene < 400; ++scene) {
    // Matrix entries adversarial or 0 (0 and -0 rows make w = 0 and w = -0 likely).
    glm::mat4 mvp;
    for (int j = 0; j < 4; ++j)
      for (int r = 0; r < 4; ++r) {
        const unsigned pick = rng() % 4;
        mvp[j][r] = pick == 0 ? 0.0f : pick == 1 ? -0.0f : adversarial(rng);
      }
    std::vector<glm::vec3> positions(2000 + scene % 8);
    for (glm::vec3& p : positions)
      p = glm::vec3(adversarial(rng), adversarial(rng), adversarial(rng));
    const auto& size = kSizes[scene % std::size(kSizes)];
    bad += compare(mvp, positions, size[0], size[1], counts);
  }
  EXPECT_EQ(bad, 0u);
  EXPECT_GT(counts.notFinite, 10000u);
  EXPECT_GT(counts.wZero, 1000u);
  EXPECT_GT(counts.wNegative, 10000u);
  EXPECT_GT(counts.nanWindow, 10000u);
  EXPECT_GT(counts.nanWindowFiniteClip, 100u);  // 0 * (1 / 0): compared bit for bit
  EXPECT_GT(counts.snapBeyondInt32, 10000u);
  EXPECT_GT(counts.vertices - counts.notFinite - counts.outside, 1000u);  // some fully inside
}

TEST(VertexTransformAvx2, MatchesScalarOnSnappingTiesAndTheInt32Edge) {
  if (!avx2Supported()) GTEST_SKIP() << "no AVX2 on this CPU";
  // clip = (x, y, 0, 1) on a 2 x 2 framebuffer: window y = y + 1, so (y + 0.5) * 256 is what
  // snapToFixed rounds: halves (ties to even) and values around 2^31, 2^32 and 2^63.
  Counts counts;
  std::vector<glm::vec3> positions;
  for (int i = -2000; i <= 2000; ++i)
    positions.emplace_back(0.0f, (static_cast<float>(i) + 0.5f) / 256.0f - 0.5f, 0.0f);
  for (const float edge : {2147483648.0f, 4294967296.0f, 9223372036854775808.0f})
    for (const float sign : {1.0f, -1.0f})
      for (float v = edge / 4.0f; v <= edge * 4.0f; v = std::nextafter(v, kInf) * 1.0001f)
        positions.emplace_back(0.0f, sign * v / 256.0f - 0.5f, 0.0f);
  EXPECT_EQ(compare(glm::mat4(1.0f), positions, 2, 2, counts), 0u);
  EXPECT_GT(counts.snapBeyondInt32, 10000u);
}

TEST(VertexTransformAvx2, MatchesScalarForEveryTailLength) {
  if (!avx2Supported()) GTEST_SKIP() << "no AVX2 on this CPU";
  std::mt19937 rng(3);
  const glm::mat4 mvp = glm::perspective(1.0f, 1.5f, 0.1f, 100.0f) *
                        glm::lookAt(glm::vec3(1, 2, 5), glm::vec3(0), glm::vec3(0, 1, 0));
  Counts counts;
  for (std::size_t n = 0; n <= 40; ++n) {
    std::vector<glm::vec3> positions(n);
    for (glm::vec3& p : positions) p = glm::vec3(adversarial(rng), adversarial(rng), 0.25f);
    EXPECT_EQ(compare(mvp, positions, 640, 480, counts), 0u) << n << " vertices";
  }
  // Nothing past count is written: a guard after the outputs stays as it was.
  const std::vector<glm::vec3> positions(13, glm::vec3(0.1f));
  std::vector<ScreenVertex<float>> screen(14, ScreenVertex<float>{{7, 7, 7}, 7});
  std::vector<std::uint32_t> code(14, 77);
  std::vector<std::int32_t> fixedY(14, 77);
  transformVerticesAvx2(mvp, positions.data(), 13, 640, 480, kNotFinite, screen.data(), code.data(),
                        fixedY.data());
  EXPECT_EQ(screen[13].window.x, 7.0f);
  EXPECT_EQ(screen[13].iw, 7.0f);
  EXPECT_EQ(code[13], 77u);
  EXPECT_EQ(fixedY[13], 77);
  EXPECT_NE(fixedY[12], 77);
}

}  // namespace
}  // namespace phongdiff::software
