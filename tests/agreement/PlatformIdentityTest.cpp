// EGL's llvmpipe gives OSMesa's llvmpipe bytes (docs/gl_reference.md, "Identical images"):
// on every bundled scene (data/scenes, data/hard) and h3, in each shading and in both
// visibilities, the colour and the triangle ids bit for bit, and explain's GL values at
// sampled pixels as explain writes them (its JSON, which round-trips every double). Both
// platforms run in this one process (they coexist: docs/gl_reference.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <optional>

#include "phongdiff/gl_reference/GlRenderer.hpp"
#include "phongdiff/report/ExplainReport.hpp"
#include "phongdiff/scene/SceneLoader.hpp"

namespace phongdiff::gl_reference {
namespace {

namespace fs = std::filesystem;

const std::string kH3 = PHONGDIFF_SHARED_DATA "/h3/scene.json";

// The software device, whatever PHONGDIFF_GL_DEVICE says.
GlOptions onPlatform(GlPlatformChoice platform) {
  GlOptions o;
  o.platform = platform;
  o.device = GlDevice{};
  return o;
}

GlRenderer& osmesaRenderer() {
  static GlRenderer r(onPlatform(GlPlatformChoice::Osmesa));
  return r;
}

GlRenderer& eglRenderer() {
  static GlRenderer r(onPlatform(GlPlatformChoice::Egl));
  return r;
}

std::vector<std::string> scenes() {
  std::vector<std::string> out;
  for (const char* dir : {"/data/scenes", "/data/hard"})
    for (const auto& e : fs::directory_iterator(std::string(PHONGDIFF_SOURCE_DIR) + dir))
      if (e.path().extension() == ".json") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  out.push_back(kH3);
  return out;
}

std::string testName(const testing::TestParamInfo<std::string>& info) {
  const fs::path p(info.param);
  std::string name = p.parent_path().filename().string() + "_" + p.stem().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

// Up to `count` pixels spread over the covered ones, and the first background pixel.
std::vector<std::pair<int, int>> samplePixels(const core::Image& image, int count) {
  std::vector<std::pair<int, int>> covered, out;
  std::optional<std::pair<int, int>> background;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const bool hit = image.primitive[static_cast<std::size_t>(y) * image.width + x] >= 0;
      if (hit) covered.push_back({x, y});
      if (!hit && !background) background = {x, y};
    }
  for (int i = 0; i < count && !covered.empty(); ++i)
    out.push_back(covered[covered.size() * static_cast<std::size_t>(i) / count]);
  if (background) out.push_back(*background);
  return out;
}

std::string explainedAt(GlRenderer& r, const scene::Scene& s, std::pair<int, int> px) {
  report::ExplainReport e;
  e.renderers.push_back(r.explain(s, px.first, px.second));
  return report::explainJson(e).dump();
}

// Explaining a pixel draws the whole scene a few times (scissored) and the painter order
// sorts it: on the 2M triangles of data/hard/subpixel that is seconds each, so scenes
// above this skip the painter variant and explain one pixel of the phong image.
constexpr std::size_t kLargeScene = 100000;

class PlatformIdentity : public testing::TestWithParam<std::string> {};

TEST_P(PlatformIdentity, EglLlvmpipeGivesOsmesaBytesAndExplanations) {
  if (!osmesaBuiltIn()) GTEST_SKIP() << "built without OSMesa: no OSMesa image to compare EGL with";
  if (!fs::exists(GetParam())) GTEST_SKIP() << GetParam() << " is absent";
  const scene::Scene s = scene::loadScene(GetParam());
  GlRenderer& osmesa = osmesaRenderer();
  GlRenderer& egl = eglRenderer();
  ASSERT_EQ(osmesa.info().platform, GlPlatform::Osmesa);
  ASSERT_EQ(egl.info().platform, GlPlatform::Egl);
  ASSERT_EQ(egl.description(), osmesa.description());  // the same llvmpipe
  struct Variant {
    scene::Shading shading;
    scene::Visibility visibility;
  };
  for (const Variant v : {Variant{scene::Shading::Gouraud, scene::Visibility::ZBuffer},
                          Variant{scene::Shading::Phong, scene::Visibility::ZBuffer},
                          Variant{scene::Shading::Flat, scene::Visibility::ZBuffer},
                          Variant{scene::Shading::Phong, scene::Visibility::Painter}}) {
    if (s.triangleCount() > kLargeScene && v.visibility == scene::Visibility::Painter) continue;
    scene::RenderOptions o;
    o.shading = v.shading;
    o.visibility = v.visibility;
    osmesa.prepare(s, o);
    egl.prepare(s, o);
    const core::Image a = osmesa.render();
    const core::Image b = egl.render();
    const std::string what = "shading " + std::to_string(static_cast<int>(v.shading)) +
                             ", visibility " + std::to_string(static_cast<int>(v.visibility));
    ASSERT_EQ(a.rgba.size(), b.rgba.size()) << what;
    EXPECT_EQ(std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(float)), 0) << what;
    EXPECT_EQ(a.primitive, b.primitive) << what;
    const bool large = s.triangleCount() > kLargeScene;
    auto pixels = samplePixels(a, large ? 1 : 5);
    ASSERT_FALSE(pixels.empty());
    if (large) pixels.resize(v.shading == scene::Shading::Phong ? 1 : 0);
    for (const auto& px : pixels)
      EXPECT_EQ(explainedAt(osmesa, s, px), explainedAt(egl, s, px))
          << what << ", pixel " << px.first << "," << px.second;
  }
}

INSTANTIATE_TEST_SUITE_P(Bundled, PlatformIdentity, testing::ValuesIn(scenes()), testName);

}  // namespace
}  // namespace phongdiff::gl_reference
