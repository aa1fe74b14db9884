#include "ScaleIndex.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <limits>

namespace phongdiff::compare {
namespace {

float fromBits(std::uint32_t u) {
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

// Every float index(e) gives must be lround(t(e) * 255): checked on a stride through the
// positive floats and, around each place where the index changes, on every float.
void expectSameAsDirect(const ErrorScale& scale) {
  const ScaleIndex index(scale);
  constexpr std::uint32_t kStride = 4099;
  long changes = 0;
  int previous = index.direct(0.0f);
  for (std::uint64_t u = 0; u <= 0x7f800000u; u += kStride) {
    const float e = fromBits(static_cast<std::uint32_t>(u));
    const int k = index.direct(e);
    ASSERT_EQ(index(e), k) << "e = " << e;
    if (k != previous) {
      ++changes;
      for (std::uint64_t v = u - kStride; v <= u; ++v) {
        const float f = fromBits(static_cast<std::uint32_t>(v));
        ASSERT_EQ(index(f), index.direct(f)) << "e = " << f;
      }
    }
    previous = k;
  }
  EXPECT_GT(changes, 200);  // the scale's 256 colours, nearly all reached on the stride
  for (float e : {0.0f, -0.0f, -1.0f, std::numeric_limits<float>::infinity(),
                  std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::max(),
                  std::numeric_limits<float>::denorm_min(), static_cast<float>(scale.lo),
                  static_cast<float>(scale.full)})
    EXPECT_EQ(index(e), index.direct(e)) << "e = " << e;
}

TEST(ScaleIndex, LogScaleGivesTheIndexOfItsDefinition) {
  ErrorScale s;
  s.log = true;
  s.lo = 3.1e-7;
  s.full = 0.31;
  expectSameAsDirect(s);
}

TEST(ScaleIndex, ShortLogScaleGivesTheIndexOfItsDefinition) {
  ErrorScale s;
  s.log = true;
  s.lo = 0.02;
  s.full = 0.2;
  expectSameAsDirect(s);
}

TEST(ScaleIndex, LinearScaleGivesTheIndexOfItsDefinition) {
  ErrorScale s;
  s.full = 0.0371;
  expectSameAsDirect(s);
}

TEST(ScaleIndex, EndsOfTheScale) {
  ErrorScale s;
  s.log = true;
  s.lo = 1e-3;
  s.full = 1.0;
  const ScaleIndex index(s);
  EXPECT_EQ(index(0.0f), 0);
  EXPECT_EQ(index(1e-3f), 0);
  EXPECT_EQ(index(1.0f), 255);
  EXPECT_EQ(index(2.0f), 255);
  EXPECT_EQ(index(std::numeric_limits<float>::quiet_NaN()), 255);
  EXPECT_EQ(index(0.0316228f), 128);  // half-way in decades: t = 0.5, 127.5 rounds up
}

}  // namespace
}  // namespace phongdiff::compare
