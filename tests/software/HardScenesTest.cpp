// Every hard-case scene (data/hard) renders without a NaN or Inf, float and oracle.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "TestScenes.hpp"
#include "phongdiff/scene/SceneLoader.hpp"

namespace phongdiff::software {
namespace {

TEST(HardScenes, NoNonFiniteValueInFloatOrOracle) {
  const std::filesystem::path dir = PHONGDIFF_SOURCE_DIR "/data/hard";
  ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir;
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::filesystem::path path = entry.path();
    // subpixel.json: 2 million triangles, six renders of it would dominate the sanitizer
    // run; HardCase.subpixel checks it (phong, software, oracle and GL).
    if (path.extension() != ".json" || path.filename() == "subpixel.json") continue;
    std::ifstream in(path);
    const nlohmann::json doc = nlohmann::json::parse(in);
    if (!doc.contains("camera")) continue;  // not a scene
    const scene::Scene s = scene::loadScene(path.string());
    ++scenes;
    for (scene::Shading sh : {scene::Shading::Gouraud, scene::Shading::Phong, scene::Shading::Flat})
      for (Precision p : {Precision::Float, Precision::Double}) {
        scene::RenderOptions o;
        o.shading = sh;
        const core::Image im = test::renderScene(s, o, p);
        long bad = 0;
        for (float v : im.rgba) bad += std::isfinite(v) ? 0 : 1;
        EXPECT_EQ(bad, 0) << path.filename() << " shading " << int(sh) << " precision " << int(p);
      }
  }
  EXPECT_GT(scenes, 10);
}

}  // namespace
}  // namespace phongdiff::software
