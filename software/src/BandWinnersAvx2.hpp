#pragma once
// The band's winner list in eight AVX2 lanes (BandWinnersAvx2.cpp, compiled with -mavx2):
// what Pipeline::shadeBand's pixel pass does, with the same result. Call only where
// avx2Supported().
#include <cstddef>
#include <cstdint>

namespace phongdiff::software {

// A slot not yet given a place in the winner list.
inline constexpr std::int32_t kUnseenWinner = -2;

// For each pixel i < pixels in order: winner[i] is a band-local triangle index or -1;
// slot[winner[i] + 1] is its place in the list (slot[0] = -1 for none), or kUnseenWinner,
// in which case it gets the next place and ids[winner[i]] is appended to list; winner[i]
// becomes that place. Returns the list's new length (from `listed`).
std::size_t listWinnersAvx2(std::int32_t* winner, std::size_t pixels, std::int32_t* slot,
                            const std::int32_t* ids, std::int32_t* list, std::size_t listed);

}  // namespace phongdiff::software
