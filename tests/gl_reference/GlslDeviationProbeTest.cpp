// GlProbe::evaluateMany, the method behind docs/accuracy.md, appendix A: every fragment must
// see its own input unchanged, whatever the bits (NaN, denormals, infinities).
#include <bit>
#include <cstdint>
#include <random>

#include <gtest/gtest.h>

#include "phongdiff/gl_reference/GlProbe.hpp"

namespace phongdiff::gl_reference {
namespace {

TEST(GlslDeviationProbe, EvaluateManyReturnsEachInputBitForBit) {
  // 2500 inputs: two full rows of 1024 and a partial third one.
  std::mt19937 rng(3);
  std::vector<glm::vec4> inputs;
  for (std::uint32_t i = 0; i < 2500; ++i) {
    // x: the index (to check the order), y: random bits, z: a denormal, w: NaN or inf.
    inputs.emplace_back(
        static_cast<float>(i), std::bit_cast<float>(static_cast<std::uint32_t>(rng())),
        std::bit_cast<float>(i + 1), std::bit_cast<float>(0x7fc00000u + i % 2 * 0x7fc00000u));
  }
  GlProbe probe;
  const std::vector<glm::vec4> out = probe.evaluateMany("probeIn", inputs);
  ASSERT_EQ(out.size(), inputs.size());
  int differ = 0;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    for (int c = 0; c < 4; ++c) {
      differ +=
          std::bit_cast<std::uint32_t>(out[i][c]) != std::bit_cast<std::uint32_t>(inputs[i][c]);
    }
  }
  EXPECT_EQ(differ, 0);
  EXPECT_EQ(out[2499].x, 2499.0f);
  // An expression of the input, and the functions argument.
  const auto twice = probe.evaluateMany("vec4(twice(probeIn.x))", inputs,
                                        "float twice(float v) { return v + v; }");
  for (std::size_t i = 0; i < inputs.size(); i += 97) EXPECT_EQ(twice[i].x, 2.0f * inputs[i].x);
  EXPECT_TRUE(probe.evaluateMany("probeIn", {}).empty());
}

}  // namespace
}  // namespace phongdiff::gl_reference
