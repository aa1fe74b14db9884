// The words of the render options, one table for every front end.
#include <gtest/gtest.h>

#include "phongdiff/scene/RenderOptionWords.hpp"

namespace phongdiff::scene {
namespace {

bool same(const Terms& a, const Terms& b) {
  return a.ambient == b.ambient && a.diffuse == b.diffuse && a.specular == b.specular;
}

TEST(RenderOptionWords, TermsNamedReadsListsAndAllAndNamesTheBadWord) {
  EXPECT_TRUE(same(*termsNamed("diffuse"), Terms{false, true, false}));
  EXPECT_TRUE(same(*termsNamed("specular,ambient"), Terms{true, false, true}));
  EXPECT_TRUE(same(*termsNamed("all"), Terms{true, true, true}));
  EXPECT_TRUE(same(*termsNamed("diffuse,all"), Terms{true, true, true}));
  std::string bad = "unchanged";
  EXPECT_FALSE(termsNamed("ambient,glow", &bad));
  EXPECT_EQ(bad, "glow");
  EXPECT_FALSE(termsNamed("ambient,,diffuse", &bad));  // an empty word is not a term
  EXPECT_EQ(bad, "");
  EXPECT_FALSE(termsNamed("", &bad));
  EXPECT_FALSE(termsNamed("Ambient"));
  // termsWord writes what termsNamed reads.
  EXPECT_EQ(termsWord(*termsNamed("specular,diffuse")), "diffuse,specular");
}

}  // namespace
}  // namespace phongdiff::scene
