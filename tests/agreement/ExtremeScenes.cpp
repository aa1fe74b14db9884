// Every extreme the loader accepts (the edges of scene/include/phongdiff/scene/Limits.hpp)
// renders finite in all three renderers: software float, the double oracle and GL
// (llvmpipe), in every shading; and the renderers agree on the pixels both drew from
// the same triangle.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>

#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/Metrics.hpp"
#include "phongdiff/gl_reference/GlRenderer.hpp"
#include "phongdiff/scene/Limits.hpp"
#include "phongdiff/scene/SceneLoader.hpp"
#include "phongdiff/software/SoftwareRenderer.hpp"

namespace phongdiff {
namespace {

using nlohmann::json;

// A plane (y = 0) under a sphere, seen from above at an angle, one light: 24 x 24.
json baseScene() {
  return json::parse(R"({
    "objects": [
      {"mesh": {"primitive": "plane", "size": 2, "subdivisions": 4}},
      {"mesh": {"primitive": "uv_sphere", "rings": 8, "segments": 12, "radius": 0.4},
       "transform": {"translate": [0, 0.5, 0]}}
    ],
    "material": {"ka": 0.1, "kd": 0.7, "ks": 0.5, "n": 20},
    "camera": {"eye": [0, 1.5, 3], "lookat": [0, 0, 0], "up": [0, 1, 0], "fovy_deg": 40},
    "image": {"width": 24, "height": 24, "background": [0, 0, 0]},
    "ambient": [0.2, 0.2, 0.2],
    "lights": [{"position": [1, 2, 2], "intensity": [1, 1, 1]}]
  })");
}

void set(json& d, const char* pointer, json v) {
  d[json::json_pointer(pointer)] = std::move(v);
}

// Every length in the scene times s (the same picture, lit the same without attenuation).
void scaleScene(json& d, double s) {
  for (json& o : d["objects"]) {
    json& t = o["transform"];
    if (t.contains("translate"))
      for (json& x : t["translate"]) x = x.get<double>() * s;
    t["scale"] = s;
  }
  for (const char* key : {"eye", "lookat"})
    for (json& x : d["camera"][key]) x = x.get<double>() * s;
  for (json& l : d["lights"])
    for (json& x : l["position"]) x = x.get<double>() * s;
}

void largestCoefficients(json& d) {
  set(d, "/material", {{"ka", 1e6}, {"kd", 1e6}, {"ks", 1e6}, {"n", 1e6}});
}

void closeToThePlane(json& d) {
  set(d, "/camera/eye", {0, 0.05, 0.05});
  set(d, "/camera/near", 2e-7);
  set(d, "/camera/far", 10);
}

struct Extreme {
  const char* name;
  std::function<void(json&)> edit;
  // Largest |float - oracle| and |GL - oracle| on pixels that drew the same triangle;
  // negative: not meaningful here (only finiteness is asserted).
  double bound;
};

void PrintTo(const Extreme& e, std::ostream* os) {
  *os << e.name;
}

const Extreme kExtremes[] = {
    {"LargestCoefficients", largestCoefficients, 1e-5},
    // 1024 lights, each with its factor at the cap (kq d^2 far below 1e-20): the largest
    // sum the model can make, 1024 * 1e20 * (kd + ks) = 2e29, still a float.
    {"LargestSumOf1024CappedLights",
     [](json& d) {
       largestCoefficients(d);
       d["lights"] = json::array();
       for (int i = 0; i < scene::limits::kMaxLights; ++i)
         d["lights"].push_back({{"position", {0.001 * (i % 32), 0.9, 0.001 * (i / 32)}},
                                {"intensity", {1, 1, 1}},
                                {"attenuation", {0, 0, 1e-30}}});
     },
     1e-5},
    {"SmallestConstantAttenuation",
     [](json& d) {
       set(d, "/lights/0/attenuation", {1e-30, 0, 0});
     },
     1e-5},
    {"SmallestLinearAndQuadraticAttenuation",
     [](json& d) {
       set(d, "/lights/0/attenuation", {0, 1e-30, 1e-30});
     },
     1e-5},
    {"LargestAttenuation",
     [](json& d) {
       set(d, "/lights/0/attenuation", {1e30, 1e30, 1e30});
     },
     1e-5},
    // Pixels 1e-7 apart around the foot of a light 1e-9 above the plane, kc = 0: the
    // denominator kq d^2 ~ 1e-44 underflows in float (a denormal, or 0 in GL).
    {"TinyDistanceWithoutConstantTerm",
     [](json& d) {
       d["objects"].erase(1);  // the sphere would hide the plane from this eye
       set(d, "/lights/0",
           {{"position", {0, 1e-9, 0}}, {"intensity", {1, 1, 1}}, {"attenuation", {0, 0, 1e-30}}});
       set(d, "/camera",
           {{"eye", {0.001, 1, 0}},
            {"lookat", {0, 0, 0}},
            {"up", {0, 0, -1}},
            {"fovy_deg", 1.2e-4}});
     },
     -1},
    // A light on a plane vertex and one at the sphere's pole vertex: d = 0 there.
    {"LightsOnTheSurface",
     [](json& d) {
       d["lights"] = {
           {{"position", {0, 0, 0}}, {"intensity", {1, 1, 1}}, {"attenuation", {0, 0, 1}}},
           {{"position", {0, 0.9, 0}}, {"intensity", {1, 0.5, 0.5}}}};
     },
     1e-5},
    // Flat: |cross(b - a, c - a)|^2 goes as edge^4, outside float range at both ends;
    // safeNormalize rescales it (before, both float renderers shaded ambient only, 0.97
    // from the oracle).
    {"LargestCoordinates", [](json& d) { scaleScene(d, 3e17); }, 1e-5},
    {"SmallestScene", [](json& d) { scaleScene(d, 1e-17); }, 1e-5},
    // Close to the plane with a near plane close to the eye, so that the nearly 180
    // degree view still covers pixels (they look out at 89.998 degrees and more).
    {"WidestFieldOfView",
     [](json& d) {
       set(d, "/camera/fovy_deg", 179.9998);
       closeToThePlane(d);
     },
     1e-5},
    {"NarrowestFieldOfView", [](json& d) { set(d, "/camera/fovy_deg", 1.2e-4); }, 1e-5},
    {"SeedCameraNarrowest",
     [](json& d) {
       d["camera"].erase("fovy_deg");
       set(d, "/camera/focal", 1);
       set(d, "/camera/sensor", {2e-6, 2e-6});
     },
     1e-5},
    {"SeedCameraWidest",
     [](json& d) {
       d["camera"].erase("fovy_deg");
       set(d, "/camera/focal", 1e-12);
       set(d, "/camera/sensor", {2e-6, 2e-6});
       closeToThePlane(d);
     },
     1e-5},
    {"LargestFarOverNear",
     [](json& d) {
       set(d, "/camera/near", 0.0625);
       set(d, "/camera/far", 6.25e6);
     },
     1e-5},
    // n = 0 (x^0 = 1, also for x = 0) and the smallest n > 0 (0^n = 0).
    {"ExponentZeroAndSmallest",
     [](json& d) {
       set(d, "/objects/0/material", {{"ka", 0.1}, {"kd", 0.7}, {"ks", 0.5}, {"n", 0}});
       set(d, "/objects/1/material", {{"ka", 0.1}, {"kd", 0.7}, {"ks", 0.5}, {"n", 1e-30}});
     },
     1e-5},
    {"EyeNextToTheSurface",
     [](json& d) {
       set(d, "/camera/eye", {0.3, 1e-12, 0.3});
     },
     -1},
};

gl_reference::GlRenderer& gl() {
  static gl_reference::GlRenderer renderer(gl_reference::GlBackend::Llvmpipe);
  return renderer;
}

long nonFinite(const core::Image& im) {
  long bad = 0;
  for (float v : im.rgba) bad += std::isfinite(v) ? 0 : 1;
  return bad;
}

class ExtremeScenes : public ::testing::TestWithParam<Extreme> {};

TEST_P(ExtremeScenes, RenderFiniteInAllThreeRenderers) {
  const Extreme& e = GetParam();
  json doc = baseScene();
  e.edit(doc);
  const scene::Scene s = scene::loadScene(doc, "", std::string(e.name) + ".json");  // accepted
  for (scene::Shading shading :
       {scene::Shading::Phong, scene::Shading::Gouraud, scene::Shading::Flat}) {
    scene::RenderOptions options;
    options.shading = shading;
    options.threads = 1;
    software::SoftwareRenderer product(software::Precision::Float);
    product.prepare(s, options);
    const core::Image f = product.render();
    software::SoftwareRenderer oracleRenderer(software::Precision::Double);
    oracleRenderer.prepare(s, options);
    const core::Image oracle = oracleRenderer.render();
    gl().prepare(s, options);
    const core::Image g = gl().render();
    const int sh = static_cast<int>(shading);
    EXPECT_EQ(nonFinite(f), 0) << "software float, shading " << sh;
    EXPECT_EQ(nonFinite(oracle), 0) << "oracle, shading " << sh;
    EXPECT_EQ(nonFinite(g), 0) << "GL, shading " << sh;
    const compare::Metrics fo = compare::compare(f, oracle).metrics;
    const compare::Metrics go = compare::compare(g, oracle).metrics;
    std::cout << e.name << " shading " << sh << ": covered " << fo.coveredA << " / " << go.coveredA
              << " / " << fo.coveredB << "; same-triangle max error float "
              << fo.classes.sameTriangle.maxAbsError << " over " << fo.classes.sameTriangle.pixels
              << ", GL " << go.classes.sameTriangle.maxAbsError << " over "
              << go.classes.sameTriangle.pixels << "\n";
    if (e.bound >= 0.0) {
      EXPECT_GT(go.classes.sameTriangle.pixels, 0) << "shading " << sh;
      EXPECT_LE(fo.classes.sameTriangle.maxAbsError, e.bound) << "float, shading " << sh;
      EXPECT_LE(go.classes.sameTriangle.maxAbsError, e.bound) << "GL, shading " << sh;
    }
  }
}

// The other render options change the arithmetic (world or eye coordinates, painter
// order, affine interpolation, precise planes, the accurate GLSL pow): still finite.
TEST_P(ExtremeScenes, RenderFiniteWithEveryOtherOption) {
  const Extreme& e = GetParam();
  json doc = baseScene();
  e.edit(doc);
  const scene::Scene s = scene::loadScene(doc, "", std::string(e.name) + ".json");
  const std::function<void(scene::RenderOptions&)> variants[] = {
      [](scene::RenderOptions& o) { o.coordinates = scene::Coordinates::World; },
      [](scene::RenderOptions& o) { o.coordinates = scene::Coordinates::CameraRelative; },
      [](scene::RenderOptions& o) { o.visibility = scene::Visibility::Painter; },
      [](scene::RenderOptions& o) { o.interpolation = scene::Interpolation::Affine; },
      [](scene::RenderOptions& o) { o.planes = scene::Planes::Precise; },
      [](scene::RenderOptions& o) { o.glslPow = scene::GlslPow::Accurate; },
  };
  for (std::size_t v = 0; v < std::size(variants); ++v) {
    for (scene::Shading shading : {scene::Shading::Phong, scene::Shading::Gouraud}) {
      scene::RenderOptions options;
      options.shading = shading;
      options.threads = 1;
      variants[v](options);
      software::SoftwareRenderer product(software::Precision::Float);
      product.prepare(s, options);
      software::SoftwareRenderer oracle(software::Precision::Double);
      oracle.prepare(s, options);
      gl().prepare(s, options);
      const int sh = static_cast<int>(shading);
      EXPECT_EQ(nonFinite(product.render()), 0) << "software float, variant " << v << ", " << sh;
      EXPECT_EQ(nonFinite(oracle.render()), 0) << "oracle, variant " << v << ", " << sh;
      EXPECT_EQ(nonFinite(gl().render()), 0) << "GL, variant " << v << ", " << sh;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Limits, ExtremeScenes, ::testing::ValuesIn(kExtremes),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace phongdiff
