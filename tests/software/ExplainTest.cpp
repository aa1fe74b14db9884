// Pipeline::explain (docs/explain.md): its value is the rendered pixel bit for bit, its
// triangle the id buffer's, its history holds the winner (the nearest for the z-buffer),
// and its barycentrics sum to 1 and interpolate the vertices to the reported position.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "../ExplainChecks.hpp"
#include "TestScenes.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/scene/ImageSize.hpp"
#include "phongdiff/scene/SceneLoader.hpp"

namespace phongdiff::software {
namespace {

const std::string kH3 = PHONGDIFF_SHARED_DATA "/h3/scene.json";

std::vector<scene::RenderOptions> allOptions() {
  std::vector<scene::RenderOptions> out;
  for (auto sh : {scene::Shading::Phong, scene::Shading::Gouraud, scene::Shading::Flat})
    for (auto vis : {scene::Visibility::ZBuffer, scene::Visibility::Painter})
      for (auto in : {scene::Interpolation::Perspective, scene::Interpolation::Affine}) {
        scene::RenderOptions o;
        o.shading = sh;
        o.visibility = vis;
        o.interpolation = in;
        o.threads = 2;
        out.push_back(o);
      }
  return out;
}

// The weights come from planes referred to the piece's first vertex: they sum to 1 within
// a few ulp. The position the renderer interpolates has llvmpipe's planes, referred to
// pixel (0, 0), whose error grows with the distance from it: |sum b_k p_k - position|
// relative to the triangle's size stays below kPositionBound (float), 1e-9 (double).
constexpr double kWeightSumBound = 1e-5;
constexpr double kPositionBound = 1e-3;

// Checks every `stride`-th pixel and counts those covered.
void checkPixelsInto(const scene::Scene& s, const scene::RenderOptions& o, Precision p, int stride,
                     int& covered) {
  SoftwareRenderer r(p);
  r.prepare(s, o);
  const core::Image image = r.render();
  covered = 0;
  for (int y = 0; y < image.height; y += stride)
    for (int x = 0; x < image.width; x += stride) {
      SCOPED_TRACE("pixel " + std::to_string(x) + "," + std::to_string(y));
      const scene::RendererExplanation e = r.explain(x, y);
      EXPECT_EQ(std::memcmp(e.value.data(), image.pixel(x, y), sizeof e.value), 0)
          << e.value[0] << " vs " << image.pixel(x, y)[0];
      const std::int32_t id = image.primitive[static_cast<std::size_t>(y) * image.width + x];
      EXPECT_EQ(e.covered, id >= 0);
      if (!e.covered) {
        EXPECT_EQ(e.winner, -1);
        continue;
      }
      ++covered;
      EXPECT_EQ(e.triangle, id);
      ASSERT_GE(e.winner, 0);
      ASSERT_LT(e.winner, static_cast<int>(e.history.size()));
      EXPECT_EQ(e.history[static_cast<std::size_t>(e.winner)].triangle, id);
      EXPECT_EQ(e.history[static_cast<std::size_t>(e.winner)].depth, e.depth);
      if (o.visibility == scene::Visibility::ZBuffer) {
        for (std::size_t i = 0; i < e.history.size(); ++i) {
          // Strictly nearer wins; a tie keeps the first drawn.
          if (static_cast<int>(i) < e.winner) {
            EXPECT_GT(e.history[i].depth, e.depth);
          }
          if (static_cast<int>(i) > e.winner) {
            EXPECT_GE(e.history[i].depth, e.depth);
          }
        }
      } else {
        EXPECT_EQ(e.winner, static_cast<int>(e.history.size()) - 1);
      }
      const glm::dvec3 b = e.barycentrics;
      EXPECT_NEAR(b.x + b.y + b.z, 1.0, kWeightSumBound);
      const scene::Mesh& mesh = s.objects[static_cast<std::size_t>(e.object)].mesh;
      if (o.shading == scene::Shading::Phong) {
        const double bound = p == Precision::Float ? kPositionBound : 1e-9;
        EXPECT_LE(phongdiff::test::barycentricPositionError(e, mesh), bound)
            << "weights " << b.x << " " << b.y << " " << b.z;
        ASSERT_TRUE(e.terms.has_value());
      }
      if (o.shading == scene::Shading::Gouraud) {
        EXPECT_EQ(e.vertexTerms.size(), 3u);
      }
    }
}

int checkPixels(const scene::Scene& s, const scene::RenderOptions& o, Precision p, int stride) {
  int covered = 0;
  checkPixelsInto(s, o, p, stride, covered);
  return covered;
}

TEST(Explain, DefaultSceneEveryOption) {
  scene::Scene s = scene::defaultScene();
  scene::setImageSize(s, 64, 48);
  for (const scene::RenderOptions& o : allOptions())
    for (const Precision p : {Precision::Float, Precision::Double}) {
      SCOPED_TRACE(std::to_string(static_cast<int>(o.shading)) + " " +
                   std::to_string(static_cast<int>(o.visibility)) + " " +
                   std::to_string(static_cast<int>(o.interpolation)));
      EXPECT_GT(checkPixels(s, o, p, 3), 20);
    }
}

TEST(Explain, H3EveryShading) {
  if (!std::filesystem::exists(kH3)) GTEST_SKIP() << kH3 << " not present";
  scene::Scene s = scene::loadScene(kH3);
  scene::setImageSize(s, 128, 128);
  for (const scene::RenderOptions& o : allOptions()) {
    if (o.interpolation == scene::Interpolation::Affine && o.shading != scene::Shading::Phong)
      continue;
    EXPECT_GT(checkPixels(s, o, Precision::Float, 9), 20);
  }
}

// A triangle through the near plane: its visible pieces are clipped, and the weights
// still refer to the scene triangle's own a, b, c.
TEST(Explain, ClippedTriangleWeightsReferToTheSceneTriangle) {
  scene::Scene s = test::makeScene(40, 30);
  test::addObject(s, {{-2, -1, -0.02}, {2, -1, -0.02}, {0, 1.5, -4}}, {{0, 1, 2}},
                  {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  for (auto in : {scene::Interpolation::Perspective, scene::Interpolation::Affine}) {
    scene::RenderOptions o;
    o.interpolation = in;
    EXPECT_GT(checkPixels(s, o, Precision::Float, 1), 100);
  }
}

TEST(Explain, BackgroundPixel) {
  scene::Scene s = test::makeScene(8, 8);
  test::addObject(s, {{-1, -1, -2}, {-0.5, -1, -2}, {-1, -0.5, -2}}, {{0, 1, 2}});
  SoftwareRenderer r;
  r.prepare(s, {});
  (void)r.render();
  const scene::RendererExplanation e = r.explain(7, 0);
  EXPECT_FALSE(e.covered);
  EXPECT_TRUE(e.history.empty());
  EXPECT_EQ(e.value[0], 0.25f);
  EXPECT_EQ(e.value[1], 0.5f);
  EXPECT_EQ(e.value[2], 0.75f);
  EXPECT_EQ(e.value[3], 0.0f);
  EXPECT_THROW((void)r.explain(8, 0), core::InputError);
}

// Two coplanar-free overlapping triangles: the history lists both in draw order.
TEST(Explain, HistoryListsHiddenFragments) {
  scene::Scene s = test::makeScene(16, 16);
  test::addObject(s, {{-1, -1, -2}, {1, -1, -2}, {0, 1, -2}}, {{0, 1, 2}});
  test::addObject(s, {{-1, -1, -3}, {1, -1, -3}, {0, 1, -3}}, {{0, 1, 2}});
  SoftwareRenderer r;
  r.prepare(s, {});
  (void)r.render();
  const scene::RendererExplanation e = r.explain(8, 9);
  ASSERT_EQ(e.history.size(), 2u);
  EXPECT_EQ(e.history[0].triangle, 0);
  EXPECT_EQ(e.history[1].triangle, 1);
  EXPECT_EQ(e.winner, 0);
  EXPECT_LT(e.history[0].depth, e.history[1].depth);
  EXPECT_EQ(e.objectName, "object0");
}

}  // namespace
}  // namespace phongdiff::software
