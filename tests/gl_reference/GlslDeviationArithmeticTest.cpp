// Basic float arithmetic in GLSL vs C++ (docs/accuracy.md, appendix A): division, sqrt,
// inversesqrt, normalize, dot, FMA contraction and denormals, on llvmpipe and (in a
// child process) softpipe. The C++ float path is IEEE: correctly rounded + - * / sqrt,
// no contraction (x86-64 baseline, no -mfma), denormals kept.
#include <cmath>
#include <iostream>
#include <random>

#include <gtest/gtest.h>

#include "GlslDeviationSupport.hpp"
#include "phongdiff/scene/PhongModel.hpp"

namespace phongdiff::gl_reference::deviation {
namespace {

constexpr std::size_t kSamples = 4096;

// Signed floats with exponents in [-20, 20]: far from overflow and denormals.
float randomFloat(std::mt19937& rng) {
  std::uniform_real_distribution<float> mantissa(1.0f, 2.0f);
  std::uniform_int_distribution<int> exponent(-20, 20);
  std::bernoulli_distribution negative(0.5);
  const float v = std::ldexp(mantissa(rng), exponent(rng));
  return negative(rng) ? -v : v;
}

enum Rounding { kDiv, kRcp, kSqrt, kRsq, kRoundingCount };
constexpr std::size_t kRsqDiffersFromCpp = 5 * kRoundingCount;  // vs 1.0f / std::sqrt(x)

std::vector<double> measureRounding(GlProbe& probe) {
  std::mt19937 rng(7);
  std::vector<glm::vec4> inputs;
  for (std::size_t i = 0; i < kSamples; ++i) {
    inputs.emplace_back(randomFloat(rng), randomFloat(rng), 0.0f, 0.0f);
  }
  const std::vector<glm::vec4> got = probe.evaluateMany(
      "vec4(probeIn.x / probeIn.y, 1.0 / probeIn.y, sqrt(abs(probeIn.x)), "
      "inversesqrt(abs(probeIn.x)))",
      inputs);
  std::vector<ErrorStats> stats(kRoundingCount);
  double rsqDiffers = 0.0;
  for (std::size_t i = 0; i < kSamples; ++i) {
    rsqDiffers += got[i].w != 1.0f / std::sqrt(std::fabs(inputs[i].x));
    const double x = inputs[i].x;
    const double y = inputs[i].y;
    // float(double op) is the correctly rounded float result (double has > 2 * 24 + 2 bits).
    stats[kDiv].add(got[i].x, x / y);
    stats[kRcp].add(got[i].y, 1.0 / y);
    stats[kSqrt].add(got[i].z, std::sqrt(std::fabs(x)));
    stats[kRsq].add(got[i].w, 1.0 / std::sqrt(std::fabs(x)));
  }
  std::vector<double> out;
  for (const ErrorStats& s : stats) {
    for (double v : s.values()) out.push_back(v);
  }
  out.push_back(rsqDiffers);
  return out;
}

void printRounding(const std::string& backend, const std::vector<double>& v) {
  const char* names[] = {"x / y", "1.0 / y", "sqrt(x)", "inversesqrt(x)"};
  for (std::size_t k = 0; k < kRoundingCount; ++k) {
    const ErrorStats s = ErrorStats::from(v, 5 * k);
    std::cout << backend << " " << names[k] << ": max ulp " << s.maxUlp << ", max rel " << s.maxRel
              << ", " << s.notRounded << "/" << s.count << " not correctly rounded\n";
  }
  std::cout << backend << " inversesqrt(x) != 1.0f / std::sqrt(x): " << v[kRsqDiffersFromCpp]
            << "\n";
}

TEST(GlslDeviation, LlvmpipeDivisionAndSqrtAreCorrectlyRoundedInversesqrtIsNot) {
  GlProbe probe;
  const std::vector<double> v = measureRounding(probe);
  ASSERT_EQ(v.size(), kRsqDiffersFromCpp + 1);
  printRounding("llvmpipe", v);
  EXPECT_EQ(ErrorStats::from(v, 5 * kDiv).notRounded, 0.0);
  EXPECT_EQ(ErrorStats::from(v, 5 * kRcp).notRounded, 0.0);
  EXPECT_EQ(ErrorStats::from(v, 5 * kSqrt).notRounded, 0.0);
  const ErrorStats rsq = ErrorStats::from(v, 5 * kRsq);
  EXPECT_LT(rsq.maxUlp, 1.5);
  EXPECT_GT(rsq.notRounded, 0.0);
  // It is 1 / sqrt(x), two correctly rounded steps, bit for bit as in C++.
  EXPECT_EQ(v[kRsqDiffersFromCpp], 0.0);
}

TEST(GlslDeviation, SoftpipeDivisionAndSqrtAreCorrectlyRounded) {
  const std::vector<double> v = measureOnSoftpipe("rounding", measureRounding);
  ASSERT_EQ(v.size(), kRsqDiffersFromCpp + 1);
  printRounding("softpipe", v);
  EXPECT_EQ(ErrorStats::from(v, 5 * kDiv).notRounded, 0.0);
  EXPECT_EQ(ErrorStats::from(v, 5 * kRcp).notRounded, 0.0);
  EXPECT_EQ(ErrorStats::from(v, 5 * kSqrt).notRounded, 0.0);
  EXPECT_LT(ErrorStats::from(v, 5 * kRsq).maxUlp, 1.5);
  EXPECT_EQ(v[kRsqDiffersFromCpp], 0.0);
}

// normalize / length vs exact, and the model's own safeNormalize / dot vs the C++ float
// functions of PhongModel.hpp bit for bit.
enum Vectors {
  kNormalize = 0,              // ErrorStats (5 values) of normalize vs exact
  kLength = 5,                 // ErrorStats of length vs exact
  kDot = 10,                   // ErrorStats of dot vs exact
  kSafeNormalizeDiffers = 15,  // components != scene::safeNormalize<float>
  kSafeNormalizeMaxUlp = 16,   // max ulp distance to it
  kDotDiffers = 17,            // != glm::dot (float)
  kDotMaxUlp = 18,
  kDotRightFirstDiffers = 19,            // != x0 y0 + (x1 y1 + x2 y2), llvmpipe's order
  kSafeNormalizeRightFirstDiffers = 20,  // != safeNormalize with that dot
  kDot2Differs = 21,                     // vec2 dot != x0 y0 + x1 y1
  kDotABRightFirstDiffers = 22,          // dot(a, b), a != b, != llvmpipe's order
  kDotABGlmDiffers = 23,                 // the same != glm::dot
  kVectorsCount = 24
};

// dot summed as llvmpipe does (measured): x0 y0 + (x1 y1 + x2 y2). glm::dot, the C++
// model and softpipe sum (x0 y0 + x1 y1) + x2 y2.
float dotRightFirst(glm::vec3 a, glm::vec3 b) {
  return a.x * b.x + (a.y * b.y + a.z * b.z);
}

std::vector<glm::vec4> randomVectors() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> component(-1.0f, 1.0f);
  std::uniform_int_distribution<int> scale(-10, 10);
  std::vector<glm::vec4> inputs;
  while (inputs.size() < kSamples) {
    const glm::vec3 v =
        glm::vec3(component(rng), component(rng), component(rng)) * std::ldexp(1.0f, scale(rng));
    if (v != glm::vec3(0.0f)) inputs.emplace_back(v, 0.0f);
  }
  return inputs;
}

std::vector<glm::vec4> randomVectors4() {
  std::mt19937 rng(13);
  std::uniform_real_distribution<float> component(-1.0f, 1.0f);
  std::vector<glm::vec4> inputs;
  for (std::size_t i = 0; i < kSamples; ++i) {
    inputs.emplace_back(component(rng), component(rng), component(rng), component(rng));
  }
  return inputs;
}

std::vector<double> measureVectors(GlProbe& probe) {
  const std::vector<glm::vec4> inputs = randomVectors();
  const auto norm = probe.evaluateMany("vec4(normalize(probeIn.xyz), length(probeIn.xyz))", inputs);
  const auto safe =
      probe.evaluateMany("vec4(safeNormalize(probeIn.xyz), dot(probeIn.xyz, probeIn.xyz))", inputs);
  ErrorStats normalizeStats, lengthStats, dotStats;
  std::vector<double> out(kVectorsCount, 0.0);
  for (std::size_t i = 0; i < kSamples; ++i) {
    const glm::vec3 v(inputs[i]);
    const glm::dvec3 d(v);
    const double len = std::sqrt(glm::dot(d, d));
    for (int c = 0; c < 3; ++c) normalizeStats.add(norm[i][c], d[c] / len);
    lengthStats.add(norm[i].w, len);
    dotStats.add(safe[i].w, glm::dot(d, d));
    const glm::vec3 cpp = scene::safeNormalize(v);
    for (int c = 0; c < 3; ++c) {
      out[kSafeNormalizeDiffers] += safe[i][c] != cpp[c];
      out[kSafeNormalizeMaxUlp] =
          std::max(out[kSafeNormalizeMaxUlp], ulpDistance(safe[i][c], cpp[c]));
    }
    out[kDotDiffers] += safe[i].w != glm::dot(v, v);
    const float len2 = dotRightFirst(v, v);
    out[kDotRightFirstDiffers] += safe[i].w != len2;
    const glm::vec3 rightFirst = v / std::sqrt(len2);  // safeNormalize with that dot
    for (int c = 0; c < 3; ++c) out[kSafeNormalizeRightFirstDiffers] += safe[i][c] != rightFirst[c];
    out[kDotMaxUlp] = std::max(out[kDotMaxUlp], ulpDistance(safe[i].w, glm::dot(v, v)));
  }
  const std::vector<glm::vec4> pairs = randomVectors4();
  // b is made from w with correctly rounded operations (so C++ has the same b) and
  // shares no factor with a (the compiler may factor x y + y z).
  const auto dots = probe.evaluateMany(
      "vec4(dot(probeIn.xy, probeIn.zw),"
      "     dot(probeIn.xyz, vec3(probeIn.w, probeIn.w * probeIn.w, sqrt(abs(probeIn.w)))),"
      "     0.0, 0.0)",
      pairs);
  for (std::size_t i = 0; i < kSamples; ++i) {
    const glm::vec4 v = pairs[i];
    out[kDot2Differs] += dots[i].x != v.x * v.z + v.y * v.w;
    const glm::vec3 a(v);
    const glm::vec3 b(v.w, v.w * v.w, std::sqrt(std::fabs(v.w)));
    out[kDotABRightFirstDiffers] += dots[i].y != dotRightFirst(a, b);
    out[kDotABGlmDiffers] += dots[i].y != glm::dot(a, b);
  }
  const std::vector<double> n = normalizeStats.values(), l = lengthStats.values(),
                            t = dotStats.values();
  std::copy(n.begin(), n.end(), out.begin() + kNormalize);
  std::copy(l.begin(), l.end(), out.begin() + kLength);
  std::copy(t.begin(), t.end(), out.begin() + kDot);
  return out;
}

void printVectors(const std::string& backend, const std::vector<double>& v) {
  const ErrorStats n = ErrorStats::from(v, kNormalize), l = ErrorStats::from(v, kLength),
                   d = ErrorStats::from(v, kDot);
  std::cout << backend << " normalize: max ulp " << n.maxUlp << " (" << n.notRounded << "/"
            << n.count << " not correctly rounded); length: max ulp " << l.maxUlp << " ("
            << l.notRounded << "); dot(v, v): max ulp " << d.maxUlp << " (" << d.notRounded
            << "); safeNormalize vs C++ float: " << v[kSafeNormalizeDiffers]
            << " components differ, max " << v[kSafeNormalizeMaxUlp]
            << " ulp; dot vs glm::dot: " << v[kDotDiffers] << " differ, max " << v[kDotMaxUlp]
            << " ulp; with dot summed x0 y0 + (x1 y1 + x2 y2): dot " << v[kDotRightFirstDiffers]
            << " differ, safeNormalize " << v[kSafeNormalizeRightFirstDiffers]
            << " differ; vec2 dot != x0 y0 + x1 y1: " << v[kDot2Differs]
            << "; dot(a, b) != x0 y0 + (x1 y1 + x2 y2): " << v[kDotABRightFirstDiffers]
            << ", != glm::dot: " << v[kDotABGlmDiffers] << "\n";
}

TEST(GlslDeviation, LlvmpipeDotSumsRightPairFirstSoSafeNormalizeDiffersFromCppByTwoUlps) {
  GlProbe probe;
  const std::vector<double> v = measureVectors(probe);
  ASSERT_EQ(v.size(), std::size_t{kVectorsCount});
  printVectors("llvmpipe", v);
  EXPECT_LT(ErrorStats::from(v, kNormalize).maxUlp, 2.5);  // v * inversesqrt(dot(v, v))
  EXPECT_LT(ErrorStats::from(v, kLength).maxUlp, 1.5);
  // A different summation order, not fused: every dot is x0 y0 + (x1 y1 + x2 y2).
  EXPECT_EQ(v[kDotRightFirstDiffers], 0.0);
  EXPECT_GT(v[kDotDiffers], 0.1 * kSamples);
  EXPECT_LE(v[kDotMaxUlp], 2.0);
  // So the model's safeNormalize differs from the C++ one by up to 2 ulps, and by
  // nothing once C++ sums in the same order (division and sqrt are correctly rounded).
  EXPECT_GT(v[kSafeNormalizeDiffers], 0.0);
  EXPECT_LE(v[kSafeNormalizeMaxUlp], 2.0);
  EXPECT_EQ(v[kSafeNormalizeRightFirstDiffers], 0.0);
  EXPECT_EQ(v[kDot2Differs], 0.0);
  EXPECT_EQ(v[kDotABRightFirstDiffers], 0.0);
  EXPECT_GT(v[kDotABGlmDiffers], 0.1 * kSamples);
}

TEST(GlslDeviation, SoftpipeDotSumsAsGlmSoSafeNormalizeMatchesCppBitForBit) {
  const std::vector<double> v = measureOnSoftpipe("vectors", measureVectors);
  ASSERT_EQ(v.size(), std::size_t{kVectorsCount});
  printVectors("softpipe", v);
  EXPECT_LT(ErrorStats::from(v, kNormalize).maxUlp, 2.5);
  EXPECT_EQ(v[kSafeNormalizeDiffers], 0.0);
  EXPECT_EQ(v[kDotDiffers], 0.0);
  EXPECT_EQ(v[kDot2Differs], 0.0);
  EXPECT_EQ(v[kDotABGlmDiffers], 0.0);
}

// a = 1 + 2^-12, c = -(1 + 2^-11): a * a = 1 + 2^-11 + 2^-24 rounds (tie to even) to
// 1 + 2^-11, so unfused a * a + c = 0 and fused fma(a, a, c) = 2^-24.
const float kA = 1.0f + 0x1p-12f;
const float kC = -(1.0f + 0x1p-11f);

enum Fma {
  kMulAdd,
  kAddMul,
  kMulSub,
  kDotFirst,
  kDotSecond,
  kDotThird,
  kDot2,
  kCppMulAdd,
  kCppDot,
  kReflectDiffers,
  kReflectMaxAbs,
  kFmaCount
};

std::vector<double> measureFma(GlProbe& probe) {
  const glm::vec4 in(kA, kC, 1.0f, 0.0f);  // uIn.z = 1, uIn.w = 0: not foldable
  const glm::vec4 a = probe.evaluate(
      "vec4(uIn.x * uIn.x + uIn.y, uIn.y + uIn.x * uIn.x, uIn.x * uIn.x - (-uIn.y), 0.0)", in);
  const glm::vec4 b = probe.evaluate(
      "vec4(dot(vec3(uIn.x, uIn.y, uIn.w), vec3(uIn.x, uIn.z, uIn.w)),"
      "     dot(vec3(uIn.y, uIn.x, uIn.w), vec3(uIn.z, uIn.x, uIn.w)),"
      "     dot(vec3(uIn.w, uIn.y, uIn.x), vec3(uIn.w, uIn.z, uIn.x)),"
      "     dot(vec2(uIn.x, uIn.y), vec2(uIn.x, uIn.z)))",
      in);
  std::vector<double> out(kFmaCount, 0.0);
  out[kMulAdd] = a.x;
  out[kAddMul] = a.y;
  out[kMulSub] = a.z;
  out[kDotFirst] = b.x;
  out[kDotSecond] = b.y;
  out[kDotThird] = b.z;
  out[kDot2] = b.w;
  volatile float va = kA, vc = kC;
  const float ca = va, cc = vc;
  out[kCppMulAdd] = ca * ca + cc;
  out[kCppDot] = glm::dot(glm::vec3(ca, cc, 0.0f), glm::vec3(ca, 1.0f, 0.0f));

  // The model's R = 2 NdotL N - L, one component per fragment, vs the same in C++.
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::vector<glm::vec4> inputs;
  for (std::size_t i = 0; i < kSamples; ++i) {
    inputs.emplace_back(std::fabs(unit(rng)), unit(rng), unit(rng), 0.0f);
  }
  const auto r = probe.evaluateMany("vec4(2.0 * probeIn.x * probeIn.y - probeIn.z)", inputs);
  for (std::size_t i = 0; i < kSamples; ++i) {
    const float cpp = 2.0f * inputs[i].x * inputs[i].y - inputs[i].z;
    out[kReflectDiffers] += r[i].x != cpp;
    out[kReflectMaxAbs] = std::max<double>(out[kReflectMaxAbs], std::fabs(r[i].x - cpp));
  }
  return out;
}

void printFma(const std::string& backend, const std::vector<double>& v) {
  std::cout << backend << " a*b+c " << v[kMulAdd] << ", c+a*b " << v[kAddMul] << ", a*b-(-c) "
            << v[kMulSub] << ", dot3 pair first/second/third " << v[kDotFirst] << "/"
            << v[kDotSecond] << "/" << v[kDotThird] << ", dot2 " << v[kDot2] << "; C++ a*b+c "
            << v[kCppMulAdd] << ", glm::dot " << v[kCppDot]
            << "; 2*NdotL*N-L: " << v[kReflectDiffers] << "/" << kSamples
            << " differ from C++, max abs " << v[kReflectMaxAbs] << "\n";
}

// Neither driver contracts a * b + c into an FMA (this CPU has FMA3; llvmpipe does not
// use it for separate GLSL operations), so the model's R = 2 NdotL N - L is bit for bit
// the C++ one.
void expectUnfused(const std::vector<double>& v) {
  EXPECT_EQ(v[kCppMulAdd], 0.0);
  EXPECT_EQ(v[kCppDot], 0.0);
  for (Fma k : {kMulAdd, kAddMul, kMulSub, kDotFirst, kDotSecond, kDotThird, kDot2}) {
    EXPECT_EQ(v[k], 0.0) << "probe " << k << " (fused would be 2^-24)";
  }
  EXPECT_EQ(v[kReflectDiffers], 0.0);
}

TEST(GlslDeviation, LlvmpipeDoesNotFuseMultiplyAdd) {
  GlProbe probe;
  const std::vector<double> v = measureFma(probe);
  ASSERT_EQ(v.size(), std::size_t{kFmaCount});
  printFma("llvmpipe", v);
  expectUnfused(v);
}

TEST(GlslDeviation, SoftpipeDoesNotFuseMultiplyAdd) {
  const std::vector<double> v = measureOnSoftpipe("fma", measureFma);
  ASSERT_EQ(v.size(), std::size_t{kFmaCount});
  printFma("softpipe", v);
  expectUnfused(v);
}

// 1e-40 is a denormal; 1e-38 * 1e-3 = 1e-41 is a denormal result; 1e-20^2 = 1e-40.
enum Denormal {
  kPassThrough,
  kTimesOne,
  kDenormalProduct,
  kGreaterThanZero,
  kTwice,
  kSafeTinyX,
  kDotTiny,
  kCppTimesOne,
  kCppProduct,
  kCppSafeTinyX,
  kDenormalCount
};

std::vector<double> measureDenormal(GlProbe& probe) {
  const glm::vec4 in(1e-40f, 1.0f, 1e-38f, 1e-3f);
  const glm::vec4 a =
      probe.evaluate("vec4(uIn.x, uIn.x * uIn.y, uIn.z * uIn.w, uIn.x > 0.0 ? 1.0 : 0.0)", in);
  const glm::vec4 b = probe.evaluate("vec4(uIn.x + uIn.x)", in);
  const glm::vec4 c = probe.evaluate("vec4(safeNormalize(uIn.xyz), dot(uIn.xyz, uIn.xyz))",
                                     glm::vec4(1e-20f, 0.0f, 0.0f, 0.0f));
  std::vector<double> out(kDenormalCount);
  out[kPassThrough] = a.x;
  out[kTimesOne] = a.y;
  out[kDenormalProduct] = a.z;
  out[kGreaterThanZero] = a.w;
  out[kTwice] = b.x;
  out[kSafeTinyX] = c.x;
  out[kDotTiny] = c.w;
  volatile float x = 1e-40f, one = 1.0f, small = 1e-38f, milli = 1e-3f, tiny = 1e-20f;
  out[kCppTimesOne] = x * one;
  out[kCppProduct] = small * milli;
  out[kCppSafeTinyX] = scene::safeNormalize(glm::vec3(tiny, 0.0f, 0.0f)).x;
  return out;
}

void printDenormal(const std::string& backend, const std::vector<double>& v) {
  std::cout << backend << " denormal: pass-through " << v[kPassThrough] << ", x*1 " << v[kTimesOne]
            << ", 1e-38*1e-3 " << v[kDenormalProduct] << ", x > 0 " << v[kGreaterThanZero]
            << ", x+x " << v[kTwice] << ", safeNormalize(1e-20,0,0).x " << v[kSafeTinyX] << " (dot "
            << v[kDotTiny] << "); C++: x*1 " << v[kCppTimesOne] << ", 1e-38*1e-3 " << v[kCppProduct]
            << ", safeNormalize.x " << v[kCppSafeTinyX] << "\n";
}

TEST(GlslDeviation, LlvmpipeFlushesDenormalsToZeroCppKeepsThem) {
  GlProbe probe;
  const std::vector<double> v = measureDenormal(probe);
  ASSERT_EQ(v.size(), std::size_t{kDenormalCount});
  printDenormal("llvmpipe", v);
  EXPECT_EQ(v[kPassThrough], double(1e-40f)) << "a moved denormal keeps its bits";
  EXPECT_EQ(v[kTimesOne], 0.0);
  EXPECT_EQ(v[kDenormalProduct], 0.0);
  EXPECT_EQ(v[kGreaterThanZero], 0.0);
  EXPECT_EQ(v[kTwice], 0.0);
  // 1e-20^2 flushes to 0; safeNormalize then rescales by the largest component (it
  // gave the zero vector before, unlike C++), so both sides give the unit vector.
  EXPECT_EQ(v[kSafeTinyX], 1.0);
  EXPECT_EQ(v[kCppTimesOne], double(1e-40f));
  EXPECT_GT(v[kCppProduct], 0.0);
  EXPECT_NEAR(v[kCppSafeTinyX], 1.0, 1e-4);
}

TEST(GlslDeviation, SoftpipeKeepsDenormalsAsCpp) {
  const std::vector<double> v = measureOnSoftpipe("denormal", measureDenormal);
  ASSERT_EQ(v.size(), std::size_t{kDenormalCount});
  printDenormal("softpipe", v);
  EXPECT_EQ(v[kPassThrough], double(1e-40f));
  EXPECT_EQ(v[kTimesOne], double(1e-40f));
  EXPECT_EQ(v[kDenormalProduct], v[kCppProduct]);
  EXPECT_EQ(v[kGreaterThanZero], 1.0);
  EXPECT_EQ(v[kTwice], 2.0 * double(1e-40f));  // exact: doubling a denormal
  EXPECT_EQ(v[kSafeTinyX], v[kCppSafeTinyX]);
}

}  // namespace
}  // namespace phongdiff::gl_reference::deviation
