#include "phongdiff/compare/ScaleBar.hpp"

#include <gtest/gtest.h>

namespace phongdiff::compare {
namespace {

TEST(ScaleBar, TickLabelsAreShort) {
  EXPECT_EQ(formatTick(0.0), "0");
  EXPECT_EQ(formatTick(0.5), "0.5");
  EXPECT_EQ(formatTick(0.025), "0.025");
  EXPECT_EQ(formatTick(1.0), "1");
  EXPECT_EQ(formatTick(1.2e-4), "1.2e-4");
  EXPECT_EQ(formatTick(1e-6), "1e-6");
  EXPECT_EQ(formatTick(0.004), "0.004");
  EXPECT_EQ(formatTick(4e-4), "4e-4");
  EXPECT_EQ(formatTick(9.96e-5), "1e-4");  // rounding carries into the exponent
}

TEST(ScaleBar, LinearTicksUseOneTwoFiveSteps) {
  const std::vector<double> unit = linearTicks(1.0);
  ASSERT_EQ(unit.size(), 6u);  // step 0.2
  EXPECT_DOUBLE_EQ(unit[1], 0.2);
  EXPECT_DOUBLE_EQ(unit[5], 1.0);
  const std::vector<double> small = linearTicks(0.0031);
  ASSERT_EQ(small.size(), 4u);  // 0, 1e-3, 2e-3, 3e-3
  EXPECT_DOUBLE_EQ(small[3], 3e-3);
  EXPECT_EQ(linearTicks(0.0), std::vector<double>{0.0});
}

TEST(ScaleBar, LogTicksArePowersOfTen) {
  const std::vector<double> t = logTicks(1e-6, 1e-2);
  ASSERT_EQ(t.size(), 5u);
  EXPECT_DOUBLE_EQ(t[0], 1e-6);
  EXPECT_DOUBLE_EQ(t[4], 1e-2);
  const std::vector<double> narrow = logTicks(2e-3, 8e-3);  // no power of ten inside
  ASSERT_EQ(narrow.size(), 2u);
  EXPECT_DOUBLE_EQ(narrow[0], 2e-3);
  EXPECT_DOUBLE_EQ(narrow[1], 8e-3);
}

}  // namespace
}  // namespace phongdiff::compare
