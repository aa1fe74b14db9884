// The light limit (scene::limits::kMaxLights = 1024) in both renderers: GL carries all
// of them in its uniform block and agrees with software; one more is refused by the
// loader for every renderer alike.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/Metrics.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/gl_reference/GlRenderer.hpp"
#include "phongdiff/scene/Limits.hpp"
#include "phongdiff/scene/SceneLoader.hpp"
#include "phongdiff/software/SoftwareRenderer.hpp"

namespace phongdiff {
namespace {

using nlohmann::json;

// A sphere lit by `count` dim lights spread over a sphere of radius 4 around it, so
// that every light adds a little to a different part of it; 40 x 40.
json manyLights(int count) {
  json d = json::parse(R"({
    "mesh": {"primitive": "uv_sphere", "rings": 12, "segments": 24},
    "material": {"ka": 0.1, "kd": 0.7, "ks": 0.5, "n": 20},
    "camera": {"eye": [0, 0, 4], "lookat": [0, 0, 0], "up": [0, 1, 0], "fovy_deg": 40},
    "image": {"width": 40, "height": 40, "background": [0, 0, 0]},
    "ambient": [0.1, 0.1, 0.1],
    "lights": []
  })");
  const double golden = std::acos(-1.0) * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double y = 1.0 - 2.0 * (i + 0.5) / count;
    const double r = std::sqrt(1.0 - y * y);
    d["lights"].push_back(
        {{"position", {4 * r * std::cos(golden * i), 4 * y, 4 * r * std::sin(golden * i)}},
         {"intensity", {2.0 / count, 1.5 / count, 1.0 / count}}});
  }
  return d;
}

core::Image renderGl(const scene::Scene& s, const scene::RenderOptions& options) {
  static gl_reference::GlRenderer gl(gl_reference::GlBackend::Llvmpipe);
  gl.prepare(s, options);
  return gl.render();
}

TEST(ManyLights, GlRenders1024LightsAndAgreesWithSoftware) {
  const scene::Scene s = scene::loadScene(manyLights(scene::limits::kMaxLights), "", "1024.json");
  ASSERT_EQ(s.lights.size(), 1024u);
  for (scene::Shading shading : {scene::Shading::Phong, scene::Shading::Gouraud}) {
    scene::RenderOptions options;
    options.shading = shading;
    software::SoftwareRenderer sw;
    sw.prepare(s, options);
    const core::Image a = sw.render();
    const core::Image b = renderGl(s, options);
    const compare::Metrics m = compare::compare(a, b).metrics;
    EXPECT_EQ(m.all.nonFinite, 0);
    EXPECT_EQ(m.all.coverageMismatch, 0);
    ASSERT_GT(m.classes.sameTriangle.pixels, 500);
    // The bound of the end-to-end agreement tests (50 dB), and per pixel well below an
    // 8-bit step.
    ASSERT_TRUE(m.all.psnrDb);
    EXPECT_GE(*m.all.psnrDb, 50.0);
    EXPECT_LT(m.classes.sameTriangle.maxAbsError, 1e-3);
    std::cout << "1024 lights, shading " << static_cast<int>(shading) << ": PSNR " << *m.all.psnrDb
              << " dB, same-triangle max error " << m.classes.sameTriangle.maxAbsError << "\n";
  }
}

// GL does not stop at some smaller count: the last lights change the picture.
TEST(ManyLights, GlUsesTheLastOfThe1024Lights) {
  json doc = manyLights(scene::limits::kMaxLights);
  const core::Image all = renderGl(scene::loadScene(doc, "", "1024.json"), {});
  for (std::size_t i = 16; i < doc["lights"].size(); ++i) doc["lights"][i]["intensity"] = {0, 0, 0};
  const core::Image first16 = renderGl(scene::loadScene(doc, "", "16.json"), {});
  const compare::Metrics m = compare::compare(all, first16).metrics;
  EXPECT_GT(m.all.maxAbsError, 0.1);
}

TEST(ManyLights, OneLightMoreThanTheLimitIsRefusedByTheLoader) {
  try {
    scene::loadScene(manyLights(scene::limits::kMaxLights + 1), "", "1025.json");
    FAIL() << "1025 lights must be refused";
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "1025.json: /lights: expected at most 1024 lights, got 1025 (the GL reference "
                 "carries them in one uniform block)");
  }
}

}  // namespace
}  // namespace phongdiff
