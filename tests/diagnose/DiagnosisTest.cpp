// diagnose on images whose answer is known without an independent renderer: phongdiff's
// own render (correct, and the tie with unclamped), noise (no variant explains it).
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/diagnose/Diagnosis.hpp"
#include "phongdiff/diagnose/VariantRenderer.hpp"
#include "phongdiff/scene/ImageSize.hpp"
#include "phongdiff/scene/SceneLoader.hpp"

namespace phongdiff::diagnose {
namespace {
using ::testing::HasSubstr;

scene::Scene courseScene() {
  scene::Scene s = scene::loadScene(PHONGDIFF_SOURCE_DIR "/tests/diagnose/scenes/course.json");
  scene::setImageSize(s, 80, 60);
  return s;
}

TEST(Diagnosis, OwnRenderIsCorrectAndTiesWithUnclampedPhong) {
  const scene::Scene s = courseScene();
  VariantRenderer renderer(s, {});
  const Diagnosis d = diagnose(s, renderer.render(Variant()));
  EXPECT_EQ(d.finding, Finding::Correct);
  EXPECT_EQ(d.best().variant.name(), "correct");
  EXPECT_FALSE(d.best().metrics.all.psnrDb.has_value());  // identical
  EXPECT_EQ(d.best().matchedPixels, 80 * 60);
  // Phong's unclamped values, saturated by the writer, are correct's very image: a tie
  // that the ranking breaks toward correct.
  ASSERT_GE(d.ranking.size(), 2u);
  EXPECT_EQ(d.ranking[1].variant.name(), "unclamped");
  EXPECT_FALSE(d.ranking[1].metrics.all.psnrDb.has_value());
  EXPECT_EQ(d.residual.metrics.all.maxAbsError, 0.0);
  const std::vector<std::string> tied = d.tiedWithBest();
  ASSERT_FALSE(tied.empty());
  EXPECT_EQ(tied.front(), "unclamped");
  EXPECT_EQ(d.toJson()["best"], "correct");
  EXPECT_EQ(d.toJson()["ranking"].size(), VariantSet::standard().variants().size());
}

TEST(Diagnosis, OwnMistakeIsNamedWithAClearMargin) {
  const scene::Scene s = courseScene();
  VariantRenderer renderer(s, {});
  const Diagnosis d = diagnose(s, renderer.render(Variant({Mistake::FlipY, Mistake::NoAmbient})));
  EXPECT_EQ(d.finding, Finding::Mistake);
  EXPECT_EQ(d.best().variant.name(), "flip_y+no_ambient");
  EXPECT_TRUE(clearlyBetter(d.best().score, d.correct().score, RankingRule{}));
  EXPECT_THAT(d.headline(), HasSubstr("upside down and without the ambient term")) << d.headline();
}

TEST(Diagnosis, NoiseIsExplainedByNoVariant) {
  const scene::Scene s = courseScene();
  core::Image noise(80, 60);
  std::mt19937 gen(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (std::size_t i = 0; i < noise.rgba.size(); ++i) noise.rgba[i] = i % 4 == 3 ? 1.0f : u(gen);
  const Diagnosis d = diagnose(s, noise);
  EXPECT_EQ(d.finding, Finding::Unexplained);
  EXPECT_LT(d.best().score.matchedShare, 0.05);
  EXPECT_EQ(d.headline().rfind("no variant explains your image", 0), 0u) << d.headline();
}

TEST(Diagnosis, RefusesAnImageOfAnotherSize) {
  const scene::Scene s = courseScene();
  EXPECT_THROW(diagnose(s, core::Image(81, 60)), core::InputError);
}

TEST(VariantRenderer, FlippedNormalsPointTheOtherWay) {
  const scene::Scene s = courseScene();
  const scene::Scene f = withFlippedNormals(s);
  ASSERT_EQ(f.objects.size(), s.objects.size());
  const scene::Mesh &a = s.objects[1].mesh, &b = f.objects[1].mesh;
  ASSERT_EQ(a.normals.size(), b.normals.size());
  EXPECT_EQ(b.normals[3], -a.normals[3]);
  EXPECT_EQ(b.triangles[0], glm::uvec3(a.triangles[0].x, a.triangles[0].z, a.triangles[0].y));
}

}  // namespace
}  // namespace phongdiff::diagnose
