// The course scene through the software renderer: invariants that hold for any
// correct render (skipped when the course data is not beside the repository).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "TestScenes.hpp"
#include "phongdiff/scene/SceneLoader.hpp"

namespace phongdiff::software {
namespace {

const std::string kH3 = PHONGDIFF_SHARED_DATA "/h3/scene.json";

TEST(H3, FloatAndOracleAgreeAndThreadsDoNotMatter) {
  if (!std::filesystem::exists(kH3)) GTEST_SKIP() << kH3 << " not present";
  const scene::Scene s = scene::loadScene(kH3);
  const int triangles = static_cast<int>(s.triangleCount());
  for (scene::Shading sh : {scene::Shading::Gouraud, scene::Shading::Phong, scene::Shading::Flat}) {
    scene::RenderOptions o;
    o.shading = sh;
    o.threads = 1;
    const core::Image one = test::renderScene(s, o);
    o.threads = 2;
    const core::Image two = test::renderScene(s, o);
    const core::Image oracle = test::renderScene(s, o, Precision::Double);
    EXPECT_EQ(one.rgba, two.rgba);
    EXPECT_EQ(one.primitive, oracle.primitive);
    EXPECT_FALSE(test::anyNaN(one));
    int covered = 0;
    float worst = 0;
    for (std::size_t p = 0; p < one.primitive.size(); ++p) {
      const std::int32_t id = one.primitive[p];
      ASSERT_LT(id, triangles);
      ASSERT_EQ(one.rgba[4 * p + 3], id >= 0 ? 1.0f : 0.0f);
      covered += id >= 0;
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(one.rgba[4 * p + c] - oracle.rgba[4 * p + c]));
    }
    EXPECT_GT(covered, one.width * one.height / 10);  // the model fills a good part of the view
    // Float planes refer to pixel (0, 0), as llvmpipe's do, and lose a few bits far
    // from it; measured up to 1.5e-4.
    EXPECT_LT(worst, 5e-4f);
  }
}

}  // namespace
}  // namespace phongdiff::software
