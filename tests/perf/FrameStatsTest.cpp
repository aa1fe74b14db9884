#include <gtest/gtest.h>

#include "phongdiff/perf/FrameStats.hpp"

namespace phongdiff::perf {
namespace {

TEST(FrameStats, QuantilesInterpolateBetweenOrderStatistics) {
  // Sorted 1 2 3 4: median at 1.5 -> 2.5; p25 at 0.75 -> 1.75; p75 at 2.25 -> 3.25.
  const FrameStats s = frameStats({4.0, 1.0, 3.0, 2.0});
  EXPECT_EQ(s.frames, 4);
  EXPECT_DOUBLE_EQ(s.medianMs, 2.5);
  EXPECT_DOUBLE_EQ(s.p25Ms, 1.75);
  EXPECT_DOUBLE_EQ(s.p75Ms, 3.25);
  EXPECT_DOUBLE_EQ(s.iqrMs(), 1.5);
  EXPECT_DOUBLE_EQ(s.minMs, 1.0);
  EXPECT_DOUBLE_EQ(s.maxMs, 4.0);
}

TEST(FrameStats, OneFrameHasNoSpreadAndNoFrameIsAllZero) {
  const FrameStats one = frameStats({7.0});
  EXPECT_DOUBLE_EQ(one.medianMs, 7.0);
  EXPECT_DOUBLE_EQ(one.iqrMs(), 0.0);
  const FrameStats none = frameStats({});
  EXPECT_EQ(none.frames, 0);
  EXPECT_DOUBLE_EQ(none.medianMs, 0.0);
}

TEST(FrameStats, JsonRoundTrips) {
  const FrameStats s = frameStats({3.0, 1.0, 2.0});
  const FrameStats back = FrameStats::fromJson(s.toJson());
  EXPECT_EQ(back.frames, 3);
  EXPECT_DOUBLE_EQ(back.medianMs, 2.0);
  EXPECT_DOUBLE_EQ(back.p75Ms, s.p75Ms);
  EXPECT_DOUBLE_EQ(s.toJson()["iqr_ms"].get<double>(), 1.0);
}

}  // namespace
}  // namespace phongdiff::perf
