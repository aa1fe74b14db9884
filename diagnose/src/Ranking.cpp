#include "phongdiff/diagnose/Ranking.hpp"

#include <algorithm>
#include <stdexcept>

namespace phongdiff::diagnose {

bool clearlyBetter(const VariantScore& a, const VariantScore& b, const RankingRule& rule) {
  // A mistake that touches few pixels (painter's order on h3: 20 of 262,144) cannot gain
  // the share margin; leaving at most clearUnmatched of b's unmatched pixels counts too.
  const double unmatchedA = 1.0 - a.matchedShare, unmatchedB = 1.0 - b.matchedShare;
  const bool moreMatched = a.matchedShare >= b.matchedShare + rule.clearShare ||
                           (unmatchedB > 0.0 && unmatchedA <= rule.clearUnmatched * unmatchedB);
  return a.psnrDb >= b.psnrDb + rule.clearDb && moreMatched;
}

bool tiesWith(const VariantScore& a, const VariantScore& top, const RankingRule& rule) {
  return a.psnrDb >= top.psnrDb - rule.tieDb && a.matchedShare >= top.matchedShare - rule.tieShare;
}

Ranking rank(const std::vector<VariantScore>& scores, const RankingRule& rule) {
  if (scores.empty() || scores[0].complexity != 0)
    throw std::invalid_argument("diagnose::rank: the first score must be correct's");
  Ranking r;
  r.order.resize(scores.size());
  for (std::size_t i = 0; i < scores.size(); ++i) r.order[i] = i;
  std::stable_sort(r.order.begin(), r.order.end(), [&](std::size_t a, std::size_t b) {
    const VariantScore &x = scores[a], &y = scores[b];
    if (x.psnrDb != y.psnrDb) return x.psnrDb > y.psnrDb;
    return x.complexity < y.complexity;
  });
  // The simplest variant in a tie with the top (first in the order among the simplest).
  const VariantScore& top = scores[r.order[0]];
  std::size_t best = r.order[0];
  for (const std::size_t i : r.order) {
    if (tiesWith(scores[i], top, rule) && scores[i].complexity < scores[best].complexity) best = i;
  }
  if (best != 0 && !clearlyBetter(scores[best], scores[0], rule)) best = 0;
  r.order.erase(std::find(r.order.begin(), r.order.end(), best));
  r.order.insert(r.order.begin(), best);
  if (scores[best].matchedShare < rule.explainsShare)
    r.finding = Finding::Unexplained;
  else
    r.finding = best == 0 ? Finding::Correct : Finding::Mistake;
  return r;
}

}  // namespace phongdiff::diagnose
