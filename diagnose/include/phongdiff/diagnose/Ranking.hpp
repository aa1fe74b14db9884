#pragma once
// How diagnose ranks its variants and names the best explanation (docs/diagnose.md,
// "The ranking rule"). Pure arithmetic on the scores, so that it is tested on its own.
#include <cstddef>
#include <string>
#include <vector>

namespace phongdiff::diagnose {

// PSNR of identical images (no error at all) as the ranking counts it.
inline constexpr double kIdenticalPsnrDb = 100.0;

struct VariantScore {
  std::string name;
  int complexity = 0;       // mistakes in it: 0 for correct, 1, or 2 for a pair
  double psnrDb = 0.0;      // of the user's image against it, kIdenticalPsnrDb when equal
  double matchedShare = 0;  // share of pixels within 1/255 (max over R, G, B), in [0, 1]
};

struct RankingRule {
  // A simpler variant this close to the top takes its place (ties break toward the
  // simpler explanation: an identical render of a mistake never beats correct).
  double tieDb = 0.25;
  double tieShare = 0.002;
  // A mistake must beat correct by clearDb and match more pixels to be named instead of
  // correct: clearShare more of all pixels, or at most clearUnmatched of correct's
  // unmatched pixels left unmatched.
  double clearDb = 1.0;
  double clearShare = 0.002;
  double clearUnmatched = 0.5;
  // The best explains the image only if at least this share of pixels matches it.
  double explainsShare = 0.5;
};

enum class Finding {
  Correct,      // the image is the scene as it should be
  Mistake,      // the image is explained by a mistake (or a pair)
  Unexplained,  // no variant explains it: the best matches too few pixels
};

struct Ranking {
  std::vector<std::size_t> order;  // indices into the scores, the best explanation first
  Finding finding = Finding::Unexplained;
};

// scores[0] must be correct (complexity 0); throws std::invalid_argument otherwise. The
// order is by PSNR, highest first (equal PSNR: the simpler first, then the index), except
// that the best explanation is moved to the front.
Ranking rank(const std::vector<VariantScore>& scores, const RankingRule& rule = {});

// Whether `a` ties with `top` under the rule's tie margins (at most tieDb lower in PSNR and
// tieShare lower in matched share).
bool tiesWith(const VariantScore& a, const VariantScore& top, const RankingRule& rule);

// Whether `a` is clearly better than `b` under the rule's clear margins.
bool clearlyBetter(const VariantScore& a, const VariantScore& b, const RankingRule& rule);

}  // namespace phongdiff::diagnose
