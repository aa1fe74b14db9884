#pragma once
// The band's winner list (Pipeline::shadeBand): a pass over the band's pixels that gives
// each winner a place in first-sight order. listWinners is the scalar pass and the rule;
// listWinnersAvx2 (BandWinnersAvx2.cpp, compiled with -mavx2, call only where
// avx2Supported()) does the same in eight lanes, with the same result.
#include <cstddef>
#include <cstdint>

namespace phongdiff::software {

// A slot not yet given a place in the winner list.
inline constexpr std::int32_t kUnseenWinner = -2;

// For each pixel i < pixels in order: winner[i] is a band-local triangle index or -1;
// slot[winner[i] + 1] is its place in the list (slot[0] = -1 for none), or kUnseenWinner,
// in which case it gets the next place and ids[winner[i]] is appended to list; winner[i]
// becomes that place. Returns the list's new length (from `listed`).
//
// listWinners is inline in the lanes' loop too: its unnamed namespace gives every file its
// own copy, so that the -mavx2 file's can never be the one baseline code calls.
namespace {
inline std::size_t listWinners(std::int32_t* winner, std::size_t pixels, std::int32_t* slot,
                               const std::int32_t* ids, std::int32_t* list, std::size_t listed) {
  for (std::size_t i = 0; i < pixels; ++i) {
    std::int32_t& s = slot[winner[i] + 1];
    if (s == kUnseenWinner) {
      s = static_cast<std::int32_t>(listed);
      list[listed++] = ids[winner[i]];
    }
    winner[i] = s;
  }
  return listed;
}
}  // namespace
std::size_t listWinnersAvx2(std::int32_t* winner, std::size_t pixels, std::int32_t* slot,
                            const std::int32_t* ids, std::int32_t* list, std::size_t listed);

}  // namespace phongdiff::software
