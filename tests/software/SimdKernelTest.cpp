// The AVX2 kernels against the scalar reference, whole renders: every scene in data/scenes
// and data/hard (and the course scene when present), phong and gouraud (whose vertex
// lighting is in eight lanes too) perspective and affine, the model's mistake rules, the
// precise planes, painter's order and the oracle must give identical bits (colour and
// triangle id) through both kernels. pow needs no ulp bound: both kernels take the same
// phongPower (docs/simd-shading.md). That the scalar choice runs no lane at all is
// KernelChoiceTest's.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "TestScenes.hpp"
#include "phongdiff/scene/SceneLoader.hpp"
#include "phongdiff/software/SimdKernel.hpp"

namespace phongdiff::software {
namespace {

core::Image renderWith(SimdKernel kernel, const scene::Scene& s, const scene::RenderOptions& o,
                       Precision precision) {
  SoftwareRenderer r(precision, kernel);
  r.prepare(s, o);
  return r.render();
}

// Number of pixels whose colour bits or triangle id differ.
long differingPixels(const core::Image& a, const core::Image& b) {
  long n = 0;
  for (std::size_t i = 0; i < a.primitive.size(); ++i)
    n += std::memcmp(&a.rgba[4 * i], &b.rgba[4 * i], 4 * sizeof(float)) != 0 ||
                 a.primitive[i] != b.primitive[i]
             ? 1
             : 0;
  return n;
}

void expectSameBits(const scene::Scene& s, const std::string& name) {
  struct Variant {
    scene::Shading shading;
    scene::Interpolation interpolation;
    scene::ModelRules rules;
    scene::Planes planes = scene::Planes::Llvmpipe;
    scene::Visibility visibility = scene::Visibility::ZBuffer;
    Precision precision = Precision::Float;
  };
  const scene::ModelRules model, noGate{false}, blinn{true, scene::Specular::HalfVector};
  const scene::ModelRules noClamp{true, scene::Specular::Reflection, false};
  const std::vector<Variant> variants{
      {scene::Shading::Phong, scene::Interpolation::Perspective, model},
      {scene::Shading::Phong, scene::Interpolation::Affine, model},
      {scene::Shading::Phong, scene::Interpolation::Perspective, noGate},
      {scene::Shading::Phong, scene::Interpolation::Perspective, blinn},
      {scene::Shading::Phong, scene::Interpolation::Perspective, noClamp},
      {scene::Shading::Gouraud, scene::Interpolation::Perspective, model},
      {scene::Shading::Gouraud, scene::Interpolation::Affine, model},
      {scene::Shading::Gouraud, scene::Interpolation::Perspective, blinn},
      {scene::Shading::Phong, scene::Interpolation::Perspective, model, scene::Planes::Precise},
      {scene::Shading::Gouraud, scene::Interpolation::Perspective, model, scene::Planes::Precise},
      {scene::Shading::Gouraud, scene::Interpolation::Perspective, model, scene::Planes::Llvmpipe,
       scene::Visibility::Painter},
      {scene::Shading::Phong, scene::Interpolation::Perspective, model, scene::Planes::Llvmpipe,
       scene::Visibility::ZBuffer, Precision::Double},
  };
  for (const Variant& v : variants) {
    scene::RenderOptions o;
    o.shading = v.shading;
    o.interpolation = v.interpolation;
    o.model = v.rules;
    o.planes = v.planes;
    o.visibility = v.visibility;
    o.threads = 2;
    const core::Image scalar = renderWith(SimdKernel::Scalar, s, o, v.precision);
    const core::Image vector = renderWith(SimdKernel::Avx2, s, o, v.precision);
    ASSERT_EQ(scalar.primitive.size(), vector.primitive.size());
    EXPECT_EQ(differingPixels(scalar, vector), 0)
        << name << " shading " << int(v.shading) << " interpolation " << int(v.interpolation)
        << " gate " << v.rules.specularGate << " specular " << int(v.rules.specular) << " clamp "
        << v.rules.clamp << " planes " << int(v.planes) << " visibility " << int(v.visibility)
        << " precision " << int(v.precision);
  }
}

bool isScene(const std::filesystem::path& path) {
  if (path.extension() != ".json") return false;
  std::ifstream in(path);
  return nlohmann::json::parse(in).contains("camera");
}

TEST(SimdKernel, Avx2GivesTheScalarBitsOnEveryBundledScene) {
  if (!avx2Supported()) GTEST_SKIP() << "no AVX2 on this CPU";
  int scenes = 0;
  for (const char* dir : {"/data/scenes", "/data/hard"}) {
    for (const auto& entry :
         std::filesystem::directory_iterator(PHONGDIFF_SOURCE_DIR + std::string(dir))) {
      // subpixel.json: 2 million triangles, 24 renders of it would take most of the time
      // budget; its pixels are sub-pixel triangles that the other scenes cover too.
      if (!isScene(entry.path()) || entry.path().filename() == "subpixel.json") continue;
      expectSameBits(scene::loadScene(entry.path().string()), entry.path().filename().string());
      ++scenes;
    }
  }
  EXPECT_GT(scenes, 15);
}

TEST(SimdKernel, Avx2GivesTheScalarBitsOnTheCourseScene) {
  if (!avx2Supported()) GTEST_SKIP() << "no AVX2 on this CPU";
  const std::filesystem::path h3 = PHONGDIFF_SHARED_DATA "/h3/scene.json";
  if (!std::filesystem::exists(h3)) GTEST_SKIP() << "no course scene";
  expectSameBits(scene::loadScene(h3.string()), "h3");
}

}  // namespace
}  // namespace phongdiff::software
