// The band's winner list in eight lanes against the scalar pass (Pipeline::shadeBand's):
// the same renumbered pixels and the same list, in first-sight order, over random bands
// with runs, uncovered pixels, winners first seen in every lane position, a list that
// continues an earlier one, and every tail length.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "BandWinners.hpp"
#include "phongdiff/software/SimdKernel.hpp"

namespace phongdiff::software {
namespace {

std::size_t listScalar(std::vector<std::int32_t>& winner, std::vector<std::int32_t>& slot,
                       const std::vector<std::int32_t>& ids, std::vector<std::int32_t>& list,
                       std::size_t listed) {
  for (std::int32_t& w : winner) {
    std::int32_t& s = slot[static_cast<std::size_t>(w + 1)];
    if (s == kUnseenWinner) {
      s = static_cast<std::int32_t>(listed);
      list[listed++] = ids[static_cast<std::size_t>(w)];
    }
    w = s;
  }
  return listed;
}

TEST(BandWinnersAvx2, SameListAndPlacesAsScalarPass) {
  if (!avx2Supported()) GTEST_SKIP() << "no AVX2 on this CPU";
  std::mt19937 rng(3);
  std::size_t groupsWithNewPlaces = 0, groupsOfEarlierPlaces = 0;
  for (int rep = 0; rep < 400; ++rep) {
    const std::size_t pixels = rep < 40 ? static_cast<std::size_t>(rep) : 1 + rng() % 5000;
    const std::size_t triangles = 1 + rng() % 300;
    std::vector<std::int32_t> ids(triangles);
    for (std::int32_t& id : ids) id = static_cast<std::int32_t>(rng() & 0x7FFFFFFF);
    std::vector<std::int32_t> winner(pixels);
    std::int32_t w = -1;
    for (std::int32_t& p : winner) {
      // Runs of one winner, as a band's pixels have, and uncovered pixels.
      if (rng() % 4 == 0) w = rng() % 5 == 0 ? -1 : static_cast<std::int32_t>(rng() % triangles);
      p = w;
    }
    // A list that already holds some winners (places given earlier).
    std::vector<std::int32_t> slot(triangles + 1, kUnseenWinner);
    slot[0] = -1;
    std::size_t listed = 0;
    std::vector<std::int32_t> list(triangles, -7), listLanes(triangles, -7);
    for (std::size_t t = 0; t < triangles; t += 7) {
      slot[t + 1] = static_cast<std::int32_t>(listed);
      list[listed] = listLanes[listed] = ids[t];
      ++listed;
    }
    std::vector<std::int32_t> winnerLanes = winner, slotLanes = slot;
    const std::size_t n = listScalar(winner, slot, ids, list, listed);
    const std::size_t nLanes = listWinnersAvx2(winnerLanes.data(), pixels, slotLanes.data(),
                                               ids.data(), listLanes.data(), listed);
    ASSERT_EQ(nLanes, n) << "rep " << rep;
    ASSERT_EQ(winnerLanes, winner) << "rep " << rep;
    ASSERT_EQ(slotLanes, slot) << "rep " << rep;
    ASSERT_EQ(listLanes, list) << "rep " << rep;
    for (std::size_t g = 0; g + 8 <= pixels; g += 8) {
      bool fresh = false;
      for (std::size_t j = g; j < g + 8; ++j)
        fresh = fresh || winner[j] >= static_cast<std::int32_t>(listed);
      ++(fresh ? groupsWithNewPlaces : groupsOfEarlierPlaces);
    }
  }
  EXPECT_GT(groupsWithNewPlaces, 1000u);
  EXPECT_GT(groupsOfEarlierPlaces, 5000u);
}

}  // namespace
}  // namespace phongdiff::software
