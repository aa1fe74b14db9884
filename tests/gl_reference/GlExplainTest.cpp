// GlRenderer::explain (docs/explain.md): its value is GL's rendered pixel bit for bit, its
// triangle GL's id buffer (and the software's: coverage is llvmpipe's), its history holds
// the winner, its barycentrics sum to 1 and interpolate the vertices to its position, and
// its terms (read back from GL) add up to its sum before the clamp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <tuple>

#include "../ExplainChecks.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/gl_reference/GlRenderer.hpp"
#include "phongdiff/scene/ImageSize.hpp"
#include "phongdiff/scene/SceneLoader.hpp"
#include "phongdiff/software/SoftwareRenderer.hpp"

namespace phongdiff::gl_reference {
namespace {
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kH3 = PHONGDIFF_SHARED_DATA "/h3/scene.json";

// GL's varyings are float on llvmpipe's planes (referred to pixel (0, 0)), like the
// software's; so is the geometry stage's barycentric varying (screen-linear in affine
// mode, as the varyings).
constexpr double kWeightSumBound = 1e-4;
constexpr double kPositionBound = 2e-3;  // of the triangle's size
constexpr double kTermSumBound = 1e-5;   // ambient + lights vs GL's own sum

GlRenderer& gl() {
  static GlRenderer renderer;
  return renderer;
}

// Up to `count` covered pixels spread over the image, and one background pixel.
std::vector<std::pair<int, int>> samplePixels(const core::Image& image, int count) {
  std::vector<std::pair<int, int>> covered, out;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.primitive[static_cast<std::size_t>(y) * image.width + x] >= 0)
        covered.push_back({x, y});
  for (int i = 0; i < count && !covered.empty(); ++i)
    out.push_back(covered[covered.size() * static_cast<std::size_t>(i) / count]);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.primitive[static_cast<std::size_t>(y) * image.width + x] < 0) {
        out.push_back({x, y});
        return out;
      }
  return out;
}

void checkTerms(const scene::ShadingTerms& t) {
  glm::dvec3 sum = t.ambient;
  for (const scene::LightTerms& l : t.lights) sum += l.diffuse + l.specular;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(sum[c], t.unclamped[c], kTermSumBound);
}

void checkScene(const scene::Scene& s, const scene::RenderOptions& o, int pixels) {
  gl().prepare(s, o);
  const core::Image image = gl().render();
  software::SoftwareRenderer sw;
  sw.prepare(s, o);
  const core::Image swImage = sw.render();
  for (const auto& [x, y] : samplePixels(image, pixels)) {
    SCOPED_TRACE("pixel " + std::to_string(x) + "," + std::to_string(y));
    const scene::RendererExplanation e = gl().explain(s, x, y);
    EXPECT_EQ(e.renderer, "gl");
    EXPECT_EQ(std::memcmp(e.value.data(), image.pixel(x, y), sizeof e.value), 0);
    if (!e.notes.empty()) {
      EXPECT_THAT(e.notes.back(), Not(HasSubstr("explain variant")));
    }
    const std::size_t at = static_cast<std::size_t>(y) * image.width + x;
    EXPECT_EQ(e.covered, image.primitive[at] >= 0);
    EXPECT_EQ(sw.explain(x, y).history.size(), e.history.size());
    if (!e.covered) {
      EXPECT_EQ(e.value[3], 0.0f);
      continue;
    }
    EXPECT_EQ(e.triangle, image.primitive[at]);
    EXPECT_EQ(e.triangle, swImage.primitive[at]);
    ASSERT_GE(e.winner, 0);
    ASSERT_LT(e.winner, static_cast<int>(e.history.size()));
    EXPECT_EQ(e.history[static_cast<std::size_t>(e.winner)].triangle, e.triangle);
    EXPECT_EQ(e.history[static_cast<std::size_t>(e.winner)].depth, e.depth);
    if (o.visibility == scene::Visibility::ZBuffer) {
      for (const scene::HistoryFragment& f : e.history) EXPECT_GE(f.depth, e.depth);
    } else {
      EXPECT_EQ(e.winner, static_cast<int>(e.history.size()) - 1);
    }
    const glm::dvec3 b = e.barycentrics;
    EXPECT_NEAR(b.x + b.y + b.z, 1.0, kWeightSumBound);
    const scene::Mesh& mesh = s.objects[static_cast<std::size_t>(e.object)].mesh;
    if (o.shading == scene::Shading::Phong) {
      EXPECT_LE(phongdiff::test::barycentricPositionError(e, mesh), kPositionBound);
    }
    if (e.terms) checkTerms(*e.terms);
    for (const scene::ShadingTerms& t : e.vertexTerms) checkTerms(t);
    EXPECT_EQ(e.vertexTerms.size(), o.shading == scene::Shading::Gouraud ? 3u : 0u);
    EXPECT_EQ(e.terms.has_value(), o.shading != scene::Shading::Gouraud);
  }
}

using Variant = std::tuple<scene::Shading, scene::Visibility, scene::Interpolation>;
class GlExplainDefault : public testing::TestWithParam<Variant> {};

TEST_P(GlExplainDefault, AgreesWithTheImage) {
  scene::Scene s = scene::defaultScene();
  scene::setImageSize(s, 64, 48);
  scene::RenderOptions o;
  std::tie(o.shading, o.visibility, o.interpolation) = GetParam();
  checkScene(s, o, 3);
}

INSTANTIATE_TEST_SUITE_P(
    EveryOption, GlExplainDefault,
    testing::Combine(
        testing::Values(scene::Shading::Phong, scene::Shading::Gouraud, scene::Shading::Flat),
        testing::Values(scene::Visibility::ZBuffer, scene::Visibility::Painter),
        testing::Values(scene::Interpolation::Perspective, scene::Interpolation::Affine)));

TEST(GlExplain, H3EveryShading) {
  if (!std::filesystem::exists(kH3)) GTEST_SKIP() << kH3 << " not present";
  scene::Scene s = scene::loadScene(kH3);
  scene::setImageSize(s, 96, 96);
  for (auto sh : {scene::Shading::Phong, scene::Shading::Gouraud, scene::Shading::Flat}) {
    scene::RenderOptions o;
    o.shading = sh;
    checkScene(s, o, 2);
  }
}

TEST(GlExplain, PixelOutsideTheImage) {
  scene::Scene s = scene::defaultScene();
  scene::setImageSize(s, 16, 8);
  gl().prepare(s, {});
  EXPECT_THROW((void)gl().explain(s, 16, 0), core::InputError);
  EXPECT_THROW((void)gl().explain(s, 0, -1), core::InputError);
}

}  // namespace
}  // namespace phongdiff::gl_reference
