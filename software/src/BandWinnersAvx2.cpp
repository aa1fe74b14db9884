#include "BandWinners.hpp"

#include <immintrin.h>

namespace phongdiff::software {

std::size_t listWinnersAvx2(std::int32_t* winner, std::size_t pixels, std::int32_t* slot,
                            const std::int32_t* ids, std::int32_t* list, std::size_t listed) {
  // Eight pixels whose winners all have a place already take theirs with one gather (none
  // where all eight are uncovered); a group with an unseen one, and the tail, go through
  // listWinners pixel by pixel, so places follow first sight exactly.
  const __m256i one = _mm256_set1_epi32(1), unseen = _mm256_set1_epi32(kUnseenWinner);
  std::size_t i = 0;
  for (; i + 8 <= pixels; i += 8) {
    __m256i* p = reinterpret_cast<__m256i*>(winner + i);
    const __m256i w = _mm256_loadu_si256(p);
    // Uncovered pixels (-1) keep -1: no gather where the eight are background.
    if (_mm256_testz_si256(_mm256_add_epi32(w, one), _mm256_add_epi32(w, one))) continue;
    const __m256i at = _mm256_i32gather_epi32(slot, _mm256_add_epi32(w, one), 4);
    if (_mm256_testz_si256(_mm256_cmpeq_epi32(at, unseen), _mm256_cmpeq_epi32(at, unseen))) {
      _mm256_storeu_si256(p, at);
      continue;
    }
    listed = listWinners(winner + i, 8, slot, ids, list, listed);
  }
  return listWinners(winner + i, pixels - i, slot, ids, list, listed);
}

}  // namespace phongdiff::software
