// NaN through GLSL built-ins vs C++ (docs/accuracy.md, appendix A, "NaN"). In the model a NaN
// can only come from its inputs (safeNormalize keeps a zero vector zero, a light at
// d == 0 is skipped): then max(NdotL, 0) and clamp(I, 0, 1) decide what the pixel shows.
#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "GlslDeviationSupport.hpp"
#include "phongdiff/scene/PhongModel.hpp"

namespace phongdiff::gl_reference::deviation {
namespace {

const float kNan = std::numeric_limits<float>::quiet_NaN();

enum Nan {
  kInputIsNan,
  kMaxNan0,
  kMax0Nan,
  kClampNan,
  kMinNan1,
  kNormalizeZero,
  kSafeNormalizeZero,
  kNanCount
};

std::vector<double> measureNan(GlProbe& probe) {
  const glm::vec4 in(kNan, 0.0f, 1.0f, 0.0f);  // uniforms: the compiler cannot fold them
  const glm::vec4 a = probe.evaluate(
      "vec4(max(uIn.x, uIn.y), max(uIn.y, uIn.x), clamp(uIn.x, uIn.y, uIn.z), "
      "min(uIn.x, uIn.z))",
      in);
  const glm::vec4 b = probe.evaluate(
      "vec4(isnan(uIn.x) ? 1.0 : 0.0, normalize(vec3(uIn.y)).x, safeNormalize(vec3(uIn.y)).x, "
      "0.0)",
      in);
  std::vector<double> out(kNanCount);
  out[kInputIsNan] = b.x;
  out[kMaxNan0] = a.x;
  out[kMax0Nan] = a.y;
  out[kClampNan] = a.z;
  out[kMinNan1] = a.w;
  out[kNormalizeZero] = b.y;
  out[kSafeNormalizeZero] = b.z;
  return out;
}

// Both drivers: normalize(0) is NaN, safeNormalize(0) is 0.
void expectNormalize(const std::vector<double>& v) {
  EXPECT_TRUE(std::isnan(v[kNormalizeZero]));
  EXPECT_EQ(v[kSafeNormalizeZero], 0.0);
}

TEST(GlslDeviation, LlvmpipeMaxMinClampReturnTheNumberForNanWhereCppReturnsNan) {
  GlProbe probe;
  const std::vector<double> v = measureNan(probe);
  ASSERT_EQ(v.size(), std::size_t{kNanCount});
  EXPECT_EQ(v[kInputIsNan], 1.0) << "the NaN reached the shader";
  // llvmpipe (x86 maxps/minps with NaN handling): the non-NaN operand, either order.
  EXPECT_EQ(v[kMaxNan0], 0.0);
  EXPECT_EQ(v[kMax0Nan], 0.0);
  EXPECT_EQ(v[kClampNan], 0.0);
  EXPECT_EQ(v[kMinNan1], 1.0);
  expectNormalize(v);
}

TEST(GlslDeviation, SoftpipeMaxMinClampForNan) {
  const std::vector<double> v = measureOnSoftpipe("nan", measureNan);
  ASSERT_EQ(v.size(), std::size_t{kNanCount});
  EXPECT_EQ(v[kInputIsNan], 1.0);
  EXPECT_EQ(v[kMaxNan0], 0.0);
  EXPECT_EQ(v[kMax0Nan], 0.0);
  EXPECT_EQ(v[kClampNan], 0.0);
  EXPECT_EQ(v[kMinNan1], 1.0);
  expectNormalize(v);
}

// The C++ side, which PhongModel.hpp uses (glm::max, glm::clamp): NaN propagates when
// it is the first operand of max, so a NaN NdotL or I stays NaN on the software path.
TEST(GlslDeviation, CppMaxAndClampPropagateNanAsFirstOperand) {
  volatile float nanValue = kNan;
  const float n = nanValue;
  EXPECT_TRUE(std::isnan(std::max(n, 0.0f)));
  EXPECT_EQ(std::max(0.0f, n), 0.0f);
  EXPECT_TRUE(std::isnan(glm::max(n, 0.0f)));
  EXPECT_EQ(glm::max(0.0f, n), 0.0f);
  EXPECT_TRUE(std::isnan(glm::clamp(n, 0.0f, 1.0f)));
  EXPECT_TRUE(std::isnan(std::clamp(n, 0.0f, 1.0f)));
  EXPECT_TRUE(std::isnan(glm::clamp(glm::vec3(n), glm::vec3(0.0f), glm::vec3(1.0f)).x));
  // safeNormalize of NaN: dot is NaN, NaN > 0 is false: the zero vector, as in GLSL.
  EXPECT_EQ(scene::safeNormalize(glm::vec3(n, 0.0f, 0.0f)), glm::vec3(0.0f));
}

}  // namespace
}  // namespace phongdiff::gl_reference::deviation
