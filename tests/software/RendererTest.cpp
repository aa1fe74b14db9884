// The Renderer interface: descriptions, option errors, degenerate input.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "TestScenes.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/OptionError.hpp"
#include "phongdiff/scene/SceneLoader.hpp"
#include "phongdiff/software/SimdKernel.hpp"

namespace phongdiff::software {
namespace {

// The kernel named is the one that runs: AVX2 only where the CPU has it.
TEST(SoftwareRenderer, DescribesPrecisionThreadsAndKernel) {
  scene::Scene s = test::makeScene(8, 8);
  scene::RenderOptions o;
  o.threads = 2;
  SoftwareRenderer f(Precision::Float, SimdKernel::Avx2), d(Precision::Double, SimdKernel::Scalar);
  f.prepare(s, o);
  d.prepare(s, o);
  EXPECT_EQ(f.description(), std::string("software float, 2 threads, ") +
                                 (avx2Supported() ? "AVX2 lanes" : "scalar"));
  EXPECT_EQ(d.description(), "oracle double, 2 threads, scalar");
}

// Bad input in an option, not in a file: the option is named as the library knows it,
// for the front end to name its own (the CLI's --threads refuses it before).
TEST(SoftwareRenderer, NegativeThreadCountIsAnOptionError) {
  scene::RenderOptions o;
  o.threads = -1;
  SoftwareRenderer r;
  try {
    r.prepare(test::makeScene(8, 8), o);
    FAIL() << "-1 threads must be refused";
  } catch (const core::OptionError& e) {
    EXPECT_EQ(e.option(), "threads");
    EXPECT_STREQ(e.what(), "expected a thread count >= 0 (0: all hardware threads), got -1");
  }
}

TEST(SoftwareRenderer, ExplainOutsideTheImageNamesNoFlag) {
  SoftwareRenderer r;
  r.prepare(test::makeScene(8, 8), {});
  (void)r.render();
  try {
    (void)r.explain(8, 0);
    FAIL() << "a pixel outside must be refused";
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "pixel 8,0: outside the 8x8 image");
  }
}

TEST(SoftwareRenderer, IndexOutOfRangeIsAnInputError) {
  scene::Scene s = test::makeScene(8, 8);
  test::addObject(s, {{0, 0, -1}, {1, 0, -1}, {0, 1, -1}}, {{0, 1, 2}});
  s.objects[0].mesh.triangles.push_back({0, 1, 7});
  SoftwareRenderer r;
  EXPECT_THROW(r.prepare(s, {}), core::InputError);
}

bool sameBytes(const core::Image& a, const core::Image& b) {
  return a.width == b.width && a.height == b.height && a.rgba.size() == b.rgba.size() &&
         a.primitive == b.primitive &&
         std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(float)) == 0;
}

// renderInto writes every pixel of an image it reuses (no stale value survives) and
// resizes one of another size: both give render()'s bytes.
TEST(SoftwareRenderer, RenderIntoOverwritesAReusedImage) {
  const scene::Scene s = scene::defaultScene();
  for (const scene::Shading shading :
       {scene::Shading::Phong, scene::Shading::Gouraud, scene::Shading::Flat}) {
    scene::RenderOptions o;
    o.shading = shading;
    o.threads = 2;
    SoftwareRenderer r;
    r.prepare(s, o);
    const core::Image expected = r.render();
    core::Image reused(s.image.width, s.image.height);
    reused.rgba.assign(reused.rgba.size(), std::numeric_limits<float>::quiet_NaN());
    reused.primitive.assign(reused.rgba.size() / 4, 7);
    r.renderInto(reused);
    EXPECT_TRUE(sameBytes(reused, expected)) << "shading " << int(shading);
    core::Image other(3, 5);
    r.renderInto(other);
    EXPECT_TRUE(sameBytes(other, expected)) << "shading " << int(shading);
  }
}

TEST(SoftwareRenderer, EmptySceneIsBackground) {
  const core::Image im = test::renderScene(test::makeScene(16, 8));
  ASSERT_EQ(im.width, 16);
  EXPECT_EQ(test::covered(im), 0);
  EXPECT_FLOAT_EQ(im.pixel(3, 4)[2], 0.75f);
  EXPECT_EQ(im.primitive.size(), 16u * 8u);
}

TEST(Degenerate, ZeroAreaAndRepeatedVerticesDrawNothingAndNoNaN) {
  scene::Scene s = test::makeScene(32, 32);
  s.lights.push_back({{0, 2, 0}, {1, 1, 1}, std::nullopt});
  scene::Material m;
  // Collinear, repeated, a point, and a vertex at the eye (w = 0).
  test::addObject(s, {{-1, -1, -2}, {0, 0, -2}, {1, 1, -2}, {0.5, -0.5, -2}, {0, 0, 0}},
                  {{0, 1, 2}, {0, 0, 3}, {3, 3, 3}, {4, 4, 1}}, {}, m);
  for (scene::Shading sh : {scene::Shading::Gouraud, scene::Shading::Phong, scene::Shading::Flat})
    for (Precision p : {Precision::Float, Precision::Double}) {
      scene::RenderOptions o;
      o.shading = sh;
      const core::Image im = test::renderScene(s, o, p);
      EXPECT_FALSE(test::anyNaN(im));
      EXPECT_EQ(test::covered(im), 0);
    }
}

// A triangle through the eye is seen edge-on: clipped at the near plane, it projects to
// a line and covers nothing, without NaN on the way.
TEST(Degenerate, TriangleThroughTheEyeCoversNothingWithoutNaN) {
  scene::Scene s = test::makeScene(32, 32);
  s.lights.push_back({{0, 2, 0}, {1, 1, 1}, std::nullopt});
  test::addObject(s, {{0, 0, 0}, {2, -1, -3}, {-2, -1, -3}}, {{0, 1, 2}}, {}, scene::Material{});
  const core::Image im = test::renderScene(s);
  EXPECT_FALSE(test::anyNaN(im));
  EXPECT_LE(test::covered(im), 32);  // at most the pixels along one line
}

}  // namespace
}  // namespace phongdiff::software
