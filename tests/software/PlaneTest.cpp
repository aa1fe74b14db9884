// Plane::at, the interpolation of every attribute: llvmpipe's order and rounding.
#include <gtest/gtest.h>

#include "PlaneSetup.hpp"

namespace phongdiff::software {
namespace {

TEST(Plane, EvaluatedWithFusedMultiplyAddsAsLlvmpipe) {
  // dadx = 1 + 2^-23, u = 3: the exact product 3 + 3 * 2^-23 lies halfway between two
  // floats and rounds to 3 + 2^-21, so mul-then-add with a0 = -3 would give 2^-21; one
  // fused multiply-add keeps the exact 3 * 2^-23 = 0x1.8p-22.
  const Plane<float> p{-3.0f, 0x1.000002p0f, 0.5f};
  EXPECT_EQ(p.at(3.0f, 0.0f), 0x1.8p-22f);
  // The v term second, fused as well: + 0.5 * 2 adds exactly 1.
  EXPECT_EQ(p.at(3.0f, 2.0f), 1.0f + 0x1.8p-22f);
}

}  // namespace
}  // namespace phongdiff::software
