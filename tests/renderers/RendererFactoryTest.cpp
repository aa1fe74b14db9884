// renderers::makeRenderer and rendererMemoryNeed: one renderer of each kind, by the
// one word table of scene::RendererKind.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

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

TEST(RendererKindWords, EveryKindHasItsOwnWordThatNamesItBack) {
  std::set<std::string> words;
  for (const RendererKind kind : {RendererKind::Software, RendererKind::Gl, RendererKind::Oracle}) {
    const std::string& word = scene::rendererKindName(kind);
    words.insert(word);
    EXPECT_EQ(scene::valueOf(scene::kRendererKindWords, word), kind) << word;
  }
  EXPECT_EQ(words.size(), 3u);
  EXPECT_EQ(scene::wordsOf(scene::kRendererKindWords),
            (std::vector<std::string>{"software", "gl", "oracle"}));
  EXPECT_FALSE(scene::valueOf(scene::kRendererKindWords, "vulkan"));
}

TEST(RendererFactory, EachKindRendersTheSceneAtItsSize) {
  const scene::Scene s = smallScene();
  for (const auto& [kind, says] : {std::pair{RendererKind::Software, "software float"},
                                   std::pair{RendererKind::Oracle, "oracle double"}}) {
    auto r = makeRenderer(kind, "llvmpipe");
    r->prepare(s, {});
    const core::Image im = r->render();
    EXPECT_EQ(im.width, 64);
    EXPECT_EQ(im.height, 48);
    EXPECT_THAT(r->description(), HasSubstr(says));
  }
  auto gl = makeRenderer(RendererKind::Gl, "llvmpipe");
  gl->prepare(s, {});
  const core::Image im = gl->render();
  EXPECT_EQ(im.width, 64);
  EXPECT_EQ(im.height, 48);
  EXPECT_THAT(gl->description(), HasSubstr("llvmpipe"));
}

TEST(RendererFactory, SoftwareAndOracleAgreeOnCoverage) {
  // Same rasterization rules, different shading precision: the same pixels covered.
  const scene::Scene s = smallScene();
  auto sw = makeRenderer(RendererKind::Software, "llvmpipe");
  auto oracle = makeRenderer(RendererKind::Oracle, "llvmpipe");
  sw->prepare(s, {});
  oracle->prepare(s, {});
  const core::Image a = sw->render(), b = oracle->render();
  long covered = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      ASSERT_EQ(a.pixel(x, y)[3], b.pixel(x, y)[3]) << x << "," << y;
      covered += a.pixel(x, y)[3] > 0.0f;
    }
  EXPECT_GT(covered, 0);
}

TEST(RendererFactory, AnUnknownBackendWordIsMisuseNotBadInput) {
  // The front ends check the word first; reaching the factory with another is our bug.
  EXPECT_THROW((void)makeRenderer(RendererKind::Gl, "vulkan"), std::logic_error);
  EXPECT_TRUE(isGlBackend("llvmpipe"));
  EXPECT_TRUE(isGlBackend("softpipe"));
  EXPECT_FALSE(isGlBackend("vulkan"));
  EXPECT_FALSE(isGlBackend(""));
}

TEST(RendererMemoryNeed, TheOracleHoldsMoreThanTheFloatRenderer) {
  const scene::Scene s = smallScene();
  const auto sw = rendererMemoryNeed(RendererKind::Software, s);
  const auto oracle = rendererMemoryNeed(RendererKind::Oracle, s);
  EXPECT_GT(sw, 0u);
  EXPECT_GT(oracle, sw);  // double attributes and colour buffers
  EXPECT_GT(rendererMemoryNeed(RendererKind::Gl, s), 0u);
}

}  // namespace
}  // namespace phongdiff::renderers
