// Software float against llvmpipe, per scene and shading, within the bounds of
// the end-to-end issue: coverage mismatch <= 0.1% of covered pixels, PSNR >= 50 dB
// on float output, and no non-finite pixel in either render.
#include <gtest/gtest.h>

#include <filesystem>

#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/Metrics.hpp"
#include "phongdiff/gl_reference/GlRenderer.hpp"
#include "phongdiff/scene/SceneLoader.hpp"
#include "phongdiff/software/SoftwareRenderer.hpp"

namespace phongdiff {
namespace {

using scene::Shading;

struct Case {
  const char* name;
  const char* scene;  // "default" or a path under PHONGDIFF_SHARED_DATA
  Shading shading;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.name;
}

gl_reference::GlRenderer& gl() {
  static gl_reference::GlRenderer renderer(gl_reference::GlBackend::Llvmpipe);
  return renderer;
}

class SoftwareVsGl : public ::testing::TestWithParam<Case> {};

TEST_P(SoftwareVsGl, CoverageAndColourAgreeWithinBounds) {
  const Case& c = GetParam();
  scene::Scene s;
  if (std::string(c.scene) == "default") {
    s = scene::defaultScene();
  } else {
    const std::string path = std::string(PHONGDIFF_SHARED_DATA) + "/" + c.scene;
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
    s = scene::loadScene(path);
  }
  scene::RenderOptions options;
  options.shading = c.shading;

  software::SoftwareRenderer sw;
  sw.prepare(s, options);
  const core::Image a = sw.render();
  gl().prepare(s, options);
  const core::Image b = gl().render();

  const compare::Metrics m = compare::compare(a, b).metrics;
  const long covered = std::max(m.coveredA, m.coveredB);
  ASSERT_GT(covered, 0) << "the scene must cover something";
  EXPECT_EQ(m.all.nonFinite, 0);
  EXPECT_LE(double(m.all.coverageMismatch), 0.001 * covered)
      << m.all.coverageMismatch << " of " << covered << " pixels";
  if (m.all.psnrDb) {  // null: colours equal
    EXPECT_GE(*m.all.psnrDb, 50.0) << "max error " << m.all.maxAbsError << " at ("
                                   << m.all.maxAbsErrorX << ", " << m.all.maxAbsErrorY << ")";
  }
  RecordProperty("psnr_db", m.all.psnrDb ? std::to_string(*m.all.psnrDb) : "inf");
  RecordProperty("coverage_mismatch", std::to_string(m.all.coverageMismatch));
}

INSTANTIATE_TEST_SUITE_P(Scenes, SoftwareVsGl,
                         ::testing::Values(Case{"DefaultPhong", "default", Shading::Phong},
                                           Case{"DefaultGouraud", "default", Shading::Gouraud},
                                           Case{"DefaultFlat", "default", Shading::Flat},
                                           Case{"H3Phong", "h3/scene.json", Shading::Phong},
                                           Case{"H3Gouraud", "h3/scene.json", Shading::Gouraud}),
                         [](const auto& info) { return std::string(info.param.name); });

// llvmpipe's pow is exp2(n log2 x); at n = 1e5 its error is the largest difference
// between the renderers (measured 90.6 dB, max 2.2e-3). --glsl-pow accurate removes it
// (measured 172 dB, max 1.2e-7): the residual before and after, pinned.
TEST(SoftwareVsGl, AccurateGlslPowRemovesTheHighExponentResidual) {
  const scene::Scene s =
      scene::loadScene(std::string(PHONGDIFF_SOURCE_DIR) + "/data/hard/highlight_n1e5.json");
  scene::RenderOptions options;
  software::SoftwareRenderer sw;
  sw.prepare(s, options);
  const core::Image a = sw.render();
  gl().prepare(s, options);
  const compare::Metrics builtin = compare::compare(a, gl().render()).metrics;
  options.glslPow = scene::GlslPow::Accurate;
  gl().prepare(s, options);
  const compare::Metrics accurate = compare::compare(a, gl().render()).metrics;
  ASSERT_TRUE(builtin.all.psnrDb && accurate.all.psnrDb);
  EXPECT_LT(*builtin.all.psnrDb, 100.0) << "llvmpipe's pow no longer deviates: update the docs";
  EXPECT_GT(builtin.all.maxAbsError, 1e-3);
  EXPECT_GT(*accurate.all.psnrDb, 160.0);
  EXPECT_LT(accurate.all.maxAbsError, 1e-6);
}

}  // namespace
}  // namespace phongdiff
