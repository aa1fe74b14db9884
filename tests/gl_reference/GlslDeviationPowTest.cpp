// pow in GLSL vs C++ (docs/accuracy.md, appendix A, "pow"): llvmpipe evaluates pow(x, y) as
// exp2(y * log2(x)) with polynomials; the float software path calls powf; the oracle
// calls std::pow in double. Measured over the model's range x = max(dot(R, V), 0) in
// [0, 1] for the exponents below, 4096 samples per exponent in one draw.
#include <cmath>
#include <iostream>
#include <random>

#include <gtest/gtest.h>

#include "GlslDeviationSupport.hpp"

namespace phongdiff::gl_reference::deviation {
namespace {

const std::vector<float> kExponents = {1.0f, 2.0f, 5.0f, 20.0f, 60.0f, 1000.0f, 1e5f};

// x in (0, 1]: uniform, log-uniform down to 2^-126 (x near 0) and the last 2048
// floats below 1 (x near 1, where the highlight is), 1 itself included.
std::vector<float> powSamples() {
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::uniform_real_distribution<float> exponent(-126.0f, 0.0f);
  std::vector<float> xs;
  for (int i = 0; i < 1024; ++i) xs.push_back(std::max(unit(rng), 1e-3f));
  for (int i = 0; i < 1024; ++i) xs.push_back(std::exp2(exponent(rng)));
  for (int k = 0; k < 2048; ++k) xs.push_back(1.0f - static_cast<float>(k) * 0x1p-24f);
  return xs;
}

struct PowErrors {
  ErrorStats gl;               // GLSL pow(x, y) vs std::pow(double(x), double(y))
  ErrorStats powf;             // std::pow(float, float) (powf, the software float path) vs the same
  double xAtMaxAbs = 0;        // where the GLSL absolute error is largest
  double differsFromPowf = 0;  // GLSL results not bit-equal to powf
};
constexpr std::size_t kPowValues = 12;

std::vector<double> measurePow(GlProbe& probe) {
  const std::vector<float> xs = powSamples();
  std::vector<double> out;
  for (float y : kExponents) {
    std::vector<glm::vec4> inputs;
    for (float x : xs) inputs.emplace_back(x, y, 0.0f, 0.0f);
    const std::vector<glm::vec4> got =
        probe.evaluateMany("vec4(pow(probeIn.x, probeIn.y))", inputs);
    ErrorStats gl;
    ErrorStats libm;
    double xAtMax = 0.0;
    double differs = 0.0;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const double exact = std::pow(static_cast<double>(xs[i]), static_cast<double>(y));
      const double before = gl.maxAbs;
      gl.add(got[i].x, exact);
      if (gl.maxAbs > before) xAtMax = xs[i];
      libm.add(std::pow(xs[i], y), exact);
      if (got[i].x != std::pow(xs[i], y)) differs += 1.0;
    }
    for (double v : gl.values()) out.push_back(v);
    for (double v : libm.values()) out.push_back(v);
    out.push_back(xAtMax);
    out.push_back(differs);
  }
  return out;
}

std::vector<PowErrors> unpack(const std::vector<double>& v) {
  std::vector<PowErrors> errors;
  for (std::size_t k = 0; k < kExponents.size() && v.size() >= kPowValues * (k + 1); ++k) {
    const std::size_t at = kPowValues * k;
    errors.push_back(
        {ErrorStats::from(v, at), ErrorStats::from(v, at + 5), v[at + 10], v[at + 11]});
  }
  return errors;
}

void print(const std::string& backend, const std::vector<PowErrors>& errors) {
  for (std::size_t k = 0; k < errors.size(); ++k) {
    const PowErrors& e = errors[k];
    std::cout << backend << " pow y=" << kExponents[k] << ": GLSL max rel " << e.gl.maxRel
              << ", max abs " << e.gl.maxAbs << " (at x=" << e.xAtMaxAbs << "), max ulp "
              << e.gl.maxUlp << ", " << e.differsFromPowf << "/" << e.gl.count
              << " differ from powf | powf max rel " << e.powf.maxRel << ", max abs "
              << e.powf.maxAbs << ", max ulp " << e.powf.maxUlp << "\n";
  }
}

// Special values of the model: x = 0 (dot(R, V) <= 0), x = 1 (R = V), n = 0.
enum Special { kPow00, kMaxPow0Y, kPowX0NotOne, kPow1YNotOne, kPhongPower00, kSpecialCount };

std::vector<double> measureSpecial(GlProbe& probe) {
  std::vector<glm::vec4> inputs = {glm::vec4(0.0f)};
  for (float y : kExponents) inputs.emplace_back(0.0f, y, 0.0f, 0.0f);
  for (float y : kExponents) inputs.emplace_back(1.0f, y, 0.0f, 0.0f);
  const std::vector<float> xs = powSamples();
  for (float x : xs) inputs.emplace_back(x, 0.0f, 0.0f, 0.0f);
  const std::vector<glm::vec4> got = probe.evaluateMany(
      "vec4(pow(probeIn.x, probeIn.y), phongPower(probeIn.x, probeIn.y), 0.0, 0.0)", inputs);
  std::vector<double> out(kSpecialCount, 0.0);
  out[kPow00] = got[0].x;
  out[kPhongPower00] = got[0].y;
  const std::size_t n = kExponents.size();
  for (std::size_t k = 1; k <= n; ++k) out[kMaxPow0Y] = std::max<double>(out[kMaxPow0Y], got[k].x);
  for (std::size_t k = n + 1; k <= 2 * n; ++k) out[kPow1YNotOne] += got[k].x != 1.0f;
  for (std::size_t k = 2 * n + 1; k < got.size(); ++k) out[kPowX0NotOne] += got[k].x != 1.0f;
  return out;
}

// Upper bounds: the measured maxima (Mesa 22.3.6, LLVM 15) rounded up. The error is
// that of t = y * log2(x): the log2 polynomial has an absolute error ~1e-7 near x = 1,
// multiplied by y, so the relative error of exp2(t) grows with y.
const std::vector<double> kLlvmpipeMaxRel = {5e-7, 1e-6, 3e-6, 1e-5, 1.5e-5, 2e-4, 2e-2};

TEST(GlslDeviation, LlvmpipePowRelativeErrorGrowsWithExponentWithinMeasuredBounds) {
  GlProbe probe;
  const std::vector<PowErrors> errors = unpack(measurePow(probe));
  ASSERT_EQ(errors.size(), kExponents.size());
  print("llvmpipe", errors);
  for (std::size_t k = 0; k < errors.size(); ++k) {
    EXPECT_LT(errors[k].gl.maxRel, kLlvmpipeMaxRel[k]) << "y = " << kExponents[k];
    // Not powf: llvmpipe's pow is an approximation, several ulps off even at y = 1.
    EXPECT_GT(errors[k].gl.maxUlp, 2.0) << "y = " << kExponents[k];
    EXPECT_GT(errors[k].differsFromPowf, 0.25 * errors[k].gl.count) << "y = " << kExponents[k];
  }
  // At the highest exponents the error is far above float rounding (6e-8).
  EXPECT_GT(errors[5].gl.maxAbs, 5e-5) << "y = 1000";
  EXPECT_GT(errors[6].gl.maxAbs, 4e-3) << "y = 1e5";
}

TEST(GlslDeviation, PowfIsWithinHalfAnUlpOfDoublePowOverTheModelRange) {
  const std::vector<float> xs = powSamples();
  for (float y : kExponents) {
    ErrorStats libm;
    for (float x : xs) libm.add(std::pow(x, y), std::pow(double(x), double(y)));
    EXPECT_LT(libm.maxUlp, 0.53) << "y = " << y;  // correctly rounded up to ties
    EXPECT_LT(libm.maxRel, 6e-8) << "y = " << y;
  }
}

TEST(GlslDeviation, SoftpipePowIsPowfBitForBit) {
  const std::vector<PowErrors> errors = unpack(measureOnSoftpipe("pow", measurePow));
  ASSERT_EQ(errors.size(), kExponents.size());
  print("softpipe", errors);
  for (std::size_t k = 0; k < errors.size(); ++k) {
    EXPECT_EQ(errors[k].differsFromPowf, 0.0) << "y = " << kExponents[k];
  }
}

void expectSpecialValues(const std::vector<double>& v, double pow00) {
  ASSERT_EQ(v.size(), std::size_t{kSpecialCount});
  EXPECT_EQ(v[kPow00], pow00);
  EXPECT_EQ(v[kMaxPow0Y], 0.0);      // pow(0, y > 0) = 0, as in C
  EXPECT_EQ(v[kPow1YNotOne], 0.0);   // pow(1, y) = 1 exactly: a full highlight stays ks
  EXPECT_EQ(v[kPowX0NotOne], 0.0);   // pow(x > 0, 0) = 1 exactly
  EXPECT_EQ(v[kPhongPower00], 1.0);  // the model's n == 0 branch: as C++ and the oracle
}

TEST(GlslDeviation, LlvmpipePowZeroZeroIsZeroOtherSpecialValuesAsC) {
  GlProbe probe;
  expectSpecialValues(measureSpecial(probe), 0.0);
  EXPECT_EQ(std::pow(0.0f, 0.0f), 1.0f);
}

TEST(GlslDeviation, SoftpipePowZeroZeroIsOneOtherSpecialValuesAsC) {
  expectSpecialValues(measureOnSoftpipe("pow_special", measureSpecial), 1.0);
}

// The model's accurate pow (RenderOptions::glslPow = Accurate, `powerOf` in
// phong_model.glsl): ln(x) = 2 atanh(s), s = (x - 1) / (x + 1), from its series near
// x = 1, where llvmpipe's log2 loses the digits that n multiplies.
const char* const kAccuratePow = "#define PHONGDIFF_ACCURATE_POW 1\n";

std::vector<double> measurePowOptions(GlProbe& probe) {
  const std::vector<float> xs = powSamples();
  std::vector<double> out;
  for (float y : kExponents) {
    std::vector<glm::vec4> inputs;
    for (float x : xs) inputs.emplace_back(x, y, 0.0f, 0.0f);
    const std::vector<glm::vec4> got = probe.evaluateMany(
        "vec4(powerOf(probeIn.x, probeIn.y), "
        "     probeIn.y == 1.0 ? probeIn.x : pow(probeIn.x, probeIn.y), 0.0, 0.0)",
        inputs, kAccuratePow);
    ErrorStats atanh;
    ErrorStats oneBranch;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const double exact = std::pow(static_cast<double>(xs[i]), static_cast<double>(y));
      atanh.add(got[i].x, exact);
      oneBranch.add(got[i].y, exact);
    }
    for (double v : atanh.values()) out.push_back(v);
    for (double v : oneBranch.values()) out.push_back(v);
  }
  return out;
}

TEST(GlslDeviation, LlvmpipeAtanhLogPowBelow3em7AbsoluteForEveryExponent) {
  GlProbe probe;
  const std::vector<double> v = measurePowOptions(probe);
  ASSERT_EQ(v.size(), 10 * kExponents.size());
  for (std::size_t k = 0; k < kExponents.size(); ++k) {
    const ErrorStats atanh = ErrorStats::from(v, 10 * k);
    const ErrorStats oneBranch = ErrorStats::from(v, 10 * k + 5);
    std::cout << "llvmpipe accurate powerOf y=" << kExponents[k] << ": max abs " << atanh.maxAbs
              << ", max rel " << atanh.maxRel << " | n == 1 ? x : pow: max abs " << oneBranch.maxAbs
              << "\n";
    EXPECT_LT(atanh.maxAbs, 3e-7) << "y = " << kExponents[k];
  }
  // n == 1 (the course scene's material) returns x itself: no error at all.
  EXPECT_EQ(ErrorStats::from(v, 5).maxAbs, 0.0);
}

}  // namespace
}  // namespace phongdiff::gl_reference::deviation
