// The ranking rule on hand-made scores (docs/diagnose.md, "The ranking rule").
#include <random>

#include <gtest/gtest.h>

#include "phongdiff/diagnose/Ranking.hpp"

namespace phongdiff::diagnose {
namespace {

VariantScore score(const char* name, int complexity, double db, double share) {
  return {name, complexity, db, share};
}

std::string bestName(const std::vector<VariantScore>& s, const Ranking& r) {
  return s[r.order.front()].name;
}

TEST(Ranking, AClearWinnerIsBestAndTheRestFollowByPsnr) {
  const std::vector<VariantScore> s = {score("correct", 0, 10.0, 0.20),
                                       score("painter", 1, 20.0, 0.60),
                                       score("mirror_x", 1, 51.4, 0.99)};
  const Ranking r = rank(s);
  EXPECT_EQ(r.finding, Finding::Mistake);
  ASSERT_EQ(r.order.size(), 3u);
  EXPECT_EQ(r.order, (std::vector<std::size_t>{2, 1, 0}));
}

TEST(Ranking, AnIdenticalMistakeTiesTowardCorrect) {
  // unclamped phong written to 8 bits is correct's very image: same figures.
  const std::vector<VariantScore> s = {score("correct", 0, 45.0, 0.98),
                                       score("unclamped", 1, 45.0, 0.98)};
  const Ranking r = rank(s);
  EXPECT_EQ(bestName(s, r), "correct");
  EXPECT_EQ(r.finding, Finding::Correct);
}

TEST(Ranking, APairWithinTheTieMarginYieldsToItsSingle) {
  const std::vector<VariantScore> s = {score("correct", 0, 12.0, 0.30),
                                       score("mirror_x", 1, 40.0, 0.97),
                                       score("mirror_x+painter", 2, 40.2, 0.971)};
  const Ranking r = rank(s);
  EXPECT_EQ(bestName(s, r), "mirror_x");
  // Past the margin the pair wins.
  const std::vector<VariantScore> t = {score("correct", 0, 12.0, 0.30),
                                       score("mirror_x", 1, 30.0, 0.95),
                                       score("mirror_x+painter", 2, 40.2, 0.99)};
  EXPECT_EQ(bestName(t, rank(t)), "mirror_x+painter");
}

TEST(Ranking, AMistakeNotClearlyBetterThanCorrectIsNotNamed) {
  // 0.6 dB better (below the 1 dB margin): correct stays the explanation, listed first.
  const std::vector<VariantScore> s = {score("correct", 0, 40.0, 0.97),
                                       score("affine", 1, 40.6, 0.975)};
  const Ranking r = rank(s);
  EXPECT_EQ(bestName(s, r), "correct");
  EXPECT_EQ(r.finding, Finding::Correct);
  EXPECT_EQ(r.order, (std::vector<std::size_t>{0, 1}));
  // Better in dB but not in matched pixels: not clearly better either.
  const std::vector<VariantScore> t = {score("correct", 0, 20.0, 0.90),
                                       score("gamma", 1, 25.0, 0.90)};
  EXPECT_EQ(bestName(t, rank(t)), "correct");
}

TEST(Ranking, AMistakeOnFewPixelsIsNamedWhenItLeavesHalfOfThemOrFewer) {
  // Painter's order in a course renderer's h3 at 512x512: 20 pixels unmatched against
  // correct, 3 against painter, 3 dB apart (the share margin of 0.2 points is out of reach).
  const double n = 512.0 * 512.0;
  const std::vector<VariantScore> s = {score("correct", 0, 48.3, 1.0 - 20 / n),
                                       score("painter", 1, 51.35, 1.0 - 3 / n)};
  const Ranking r = rank(s);
  EXPECT_EQ(bestName(s, r), "painter");
  EXPECT_EQ(r.finding, Finding::Mistake);
  // Fewer unmatched pixels, but more than half of correct's left: not clearly better.
  const std::vector<VariantScore> t = {score("correct", 0, 48.3, 1.0 - 20 / n),
                                       score("painter", 1, 51.35, 1.0 - 11 / n)};
  EXPECT_EQ(bestName(t, rank(t)), "correct");
  // Correct matching every pixel cannot be beaten this way.
  const std::vector<VariantScore> u = {score("correct", 0, 60.0, 1.0),
                                       score("affine", 1, 62.0, 1.0)};
  EXPECT_EQ(bestName(u, rank(u)), "correct");
}

TEST(Ranking, NoiseIsExplainedByNoVariant) {
  // Scores as uniform noise gives them: a few dB apart, about 2/255 of pixels matched.
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> db(6.0, 11.0), share(0.006, 0.010);
  std::vector<VariantScore> s = {score("correct", 0, db(gen), share(gen))};
  for (int i = 0; i < 60; ++i) s.push_back(score("v", 1 + i % 2, db(gen), share(gen)));
  const Ranking r = rank(s);
  EXPECT_EQ(r.finding, Finding::Unexplained);
  EXPECT_EQ(r.order.size(), s.size());
}

TEST(Ranking, EqualPsnrKeepsTheSimplerThenTheListOrder) {
  const std::vector<VariantScore> s = {score("correct", 0, 10.0, 0.1), score("b", 2, 30.0, 0.9),
                                       score("a", 1, 30.0, 0.9), score("c", 1, 30.0, 0.9)};
  const Ranking r = rank(s);
  EXPECT_EQ(r.order, (std::vector<std::size_t>{2, 3, 1, 0}));
}

TEST(Ranking, TiesAreWithinBothTieMargins) {
  const RankingRule rule;
  const VariantScore top = score("mirror_x", 1, 40.0, 0.98);
  EXPECT_TRUE(tiesWith(score("a", 2, 40.0 - 0.2, 0.98 - 0.001), top, rule));
  EXPECT_FALSE(tiesWith(score("b", 2, 40.0 - 0.3, 0.98), top, rule));
  EXPECT_FALSE(tiesWith(score("c", 2, 40.0, 0.98 - 0.003), top, rule));
  EXPECT_TRUE(clearlyBetter(score("d", 1, 41.0, 0.982), score("correct", 0, 40.0, 0.98), rule));
  EXPECT_FALSE(clearlyBetter(score("e", 1, 40.9, 0.99), score("correct", 0, 40.0, 0.98), rule));
}

TEST(Ranking, RefusesScoresThatDoNotStartWithCorrect) {
  EXPECT_THROW(rank({}), std::invalid_argument);
  EXPECT_THROW(rank({score("painter", 1, 1.0, 0.1)}), std::invalid_argument);
}

}  // namespace
}  // namespace phongdiff::diagnose
