// renderers::explainPixel: software, GL and the oracle explain one pixel, in that order,
// each with the value its own render wrote there.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/core/OptionError.hpp"
#include "phongdiff/renderers/PixelExplain.hpp"
#include "phongdiff/renderers/RendererFactory.hpp"
#include "phongdiff/scene/ImageSize.hpp"
#include "phongdiff/scene/SceneLoader.hpp"

namespace phongdiff::renderers {
namespace {

using scene::RendererKind;
using ::testing::HasSubstr;

scene::Scene smallScene() {
  scene::Scene s = scene::defaultScene();
  scene::setImageSize(s, 64, 48);
  return s;
}

TEST(PixelExplain, GivesSoftwareGlOracleEachWithItsRendersValue) {
  const scene::Scene s = smallScene();
  const int x = 32, y = 24;  // the default scene's object covers the centre
  const PixelExplanations all = explainPixel(s, {}, "llvmpipe", {}, x, y);
  const auto& e = all.renderers;
  ASSERT_EQ(e.size(), 3u);
  const RendererKind kinds[] = {RendererKind::Software, RendererKind::Gl, RendererKind::Oracle};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(e[i].renderer, scene::rendererKindName(kinds[i]));
    auto r = makeRenderer(kinds[i], "llvmpipe");
    r->prepare(s, {});
    const core::Image im = r->render();
    EXPECT_TRUE(e[i].covered) << e[i].renderer;
    for (int c = 0; c < 4; ++c)
      EXPECT_EQ(e[i].value[c], im.pixel(x, y)[c]) << e[i].renderer << " channel " << c;
    if (kinds[i] == RendererKind::Gl) {  // and what made GL's value
      EXPECT_EQ(all.glDescription, r->description());
      EXPECT_EQ(all.glProvenance, r->provenance());
    }
  }
}

TEST(PixelExplain, APixelOutsideTheImageIsBadInput) {
  EXPECT_THROW((void)explainPixel(smallScene(), {}, "llvmpipe", {}, 64, 0), core::InputError);
  try {
    (void)explainPixel(smallScene(), {}, "llvmpipe", {}, 3, -1);
    FAIL() << "a pixel above the image was explained";
  } catch (const core::OptionError& e) {
    EXPECT_EQ(e.option(), "pixel");  // the front end names its own flag or keyword
    EXPECT_THAT(e.what(), HasSubstr("(3, -1): outside the 64x48 image (x in 0..63, y in 0..47"));
  }
}

TEST(PixelExplain, RefusesABudgetBelowItsNeedBeforeRendering) {
  const scene::Scene s = smallScene();
  const std::uint64_t before = core::MemoryBudget::limit();
  core::MemoryBudget::setLimit(explainMemoryNeed(s) - 1);
  EXPECT_THROW((void)explainPixel(s, {}, "llvmpipe", {}, 32, 24), core::InputError);
  core::MemoryBudget::setLimit(before);
}

TEST(PixelExplainMemory, HoldsAtLeastTheLargestRendererAndGlsAttachments) {
  const scene::Scene s = smallScene();
  const auto need = explainMemoryNeed(s);
  EXPECT_GE(need, rendererMemoryNeed(RendererKind::Oracle, s));
  EXPECT_GE(need, rendererMemoryNeed(RendererKind::Gl, s) + 4u * 16u * 64u * 48u);
}

}  // namespace
}  // namespace phongdiff::renderers
