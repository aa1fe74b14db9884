// Depth test, painter order, full coverage and thread independence of whole renders.
#include <gtest/gtest.h>

#include "TestScenes.hpp"

namespace phongdiff::software {
namespace {

using test::addObject;
using test::makeScene;
using test::renderScene;

TEST(Coverage, FullScreenQuadCoversEveryPixelOnce) {
  scene::Scene s = makeScene(80, 60);
  addObject(s, {{-1.5, -1.5, -1}, {1.5, -1.5, -1}, {1.5, 1.5, -1}, {-1.5, 1.5, -1}},
            {{0, 1, 2}, {0, 2, 3}});
  const core::Image im = renderScene(s);
  EXPECT_EQ(test::covered(im), 80 * 60);
  int first = 0, second = 0;
  for (std::int32_t p : im.primitive) (p == 0 ? first : second) += (p == 0 || p == 1) ? 1 : 0;
  EXPECT_EQ(first + second, 80 * 60);
  // Worked by hand: fovy 90 and aspect 4/3 put the quad's corners at window x = 40 +- 45,
  // y = 30 +- 45, so the diagonal runs from (-5, -15) to (85, 75): y = x - 10. Triangle 0
  // (corners 0, 1, 2) lies below and right of it: the pixels whose centre (i + 0.5,
  // j + 0.5) has j < i - 10, and the 60 centres on it (j == i - 10), since the diagonal is
  // its left edge, which the fill rule includes (and triangle 1's right edge, which it
  // excludes): 2370 + 60.
  int below = 0;
  for (int j = 0; j < 60; ++j)
    for (int i = 0; i < 80; ++i) below += j <= i - 10 ? 1 : 0;
  ASSERT_EQ(below, 2430);
  EXPECT_EQ(first, below);
}

TEST(Depth, NearerTriangleWinsInEitherDrawOrder) {
  for (bool nearFirst : {true, false}) {
    scene::Scene s = makeScene(50, 50);
    const std::vector<glm::dvec3> nearTri{{-1, -1, -2}, {1, -1, -2}, {0, 1, -2}};
    const std::vector<glm::dvec3> farTri{{-2, -2, -3}, {2, -2, -3}, {0, 2, -3}};
    addObject(s, nearFirst ? nearTri : farTri, {{0, 1, 2}},
              std::vector<glm::dvec3>(3, nearFirst ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
    addObject(s, nearFirst ? farTri : nearTri, {{0, 1, 2}},
              std::vector<glm::dvec3>(3, nearFirst ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0)));
    const core::Image im = renderScene(s);
    const int nearId = nearFirst ? 0 : 1;
    EXPECT_EQ(im.primitive[25 * 50 + 25], nearId);
    EXPECT_FLOAT_EQ(im.pixel(25, 25)[0], 1.0f);  // the near triangle is red
    EXPECT_FLOAT_EQ(im.pixel(25, 25)[1], 0.0f);
  }
}

// A: large, mostly far (mean z = -33.8) but near the eye where it covers pixel P;
// B: small at z = -5 covering P too. The depth buffer shows A at P; the painter draws
// far to near (A, then B) without a depth test, so B is drawn over it.
TEST(Painter, DrawsFarToNearWithoutDepthTest) {
  scene::Scene s = makeScene(100, 100);
  addObject(s, {{-1, -2, -5}, {1, -2, -5}, {0, 0.5, -5}}, {{0, 1, 2}});  // B first in scene order
  addObject(s, {{0, 0, -1.5}, {-40, -40, -50}, {40, -40, -50}}, {{0, 1, 2}});  // A
  const int px = 50, py = 45, row = 99 - py;  // GL pixel (50, 45): ndc (0.01, -0.09)
  scene::RenderOptions z;
  EXPECT_EQ(renderScene(s, z).primitive[row * 100 + px], 1);  // A (id 1) is nearer at P
  scene::RenderOptions painter;
  painter.visibility = scene::Visibility::Painter;
  EXPECT_EQ(renderScene(s, painter).primitive[row * 100 + px], 0);  // B drawn last
}

TEST(Painter, NonOverlappingDepthsAgreeWithDepthBuffer) {
  scene::Scene s = makeScene(40, 40);
  addObject(s, {{-1, -1, -2}, {1, -1, -2}, {0, 1, -2}}, {{0, 1, 2}});
  addObject(s, {{-2, -2, -3}, {2, -2, -3}, {0, 2, -3}}, {{0, 1, 2}});
  scene::RenderOptions painter;
  painter.visibility = scene::Visibility::Painter;
  EXPECT_EQ(renderScene(s).primitive, renderScene(s, painter).primitive);
}

scene::Scene litSphere(int w, int h) {
  scene::Scene s = makeScene(w, h);
  s.ambient = glm::dvec3(0.2);
  s.lights.push_back({{3, 4, 2}, {1, 1, 1}, std::nullopt});
  s.lights.push_back({{-4, 1, 0}, {0.5, 0.3, 0.2}, scene::Attenuation{1, 0.05, 0.01}});
  scene::Material m;
  m.n = 20;
  test::addSphere(s, {0.1, -0.05, -3}, 1.2, 40, 80, m);
  return s;
}

TEST(Threads, ImageDoesNotDependOnThreadCount) {
  const scene::Scene s = litSphere(173, 131);  // bands do not divide the height
  for (scene::Shading sh : {scene::Shading::Phong, scene::Shading::Gouraud}) {
    scene::RenderOptions o;
    o.shading = sh;
    o.threads = 1;
    const core::Image one = renderScene(s, o);
    ASSERT_GT(test::covered(one), 2000);
    for (int t : {2, 3, 5}) {
      o.threads = t;
      const core::Image many = renderScene(s, o);
      EXPECT_EQ(one.rgba, many.rgba) << t << " threads";
      EXPECT_EQ(one.primitive, many.primitive) << t << " threads";
    }
  }
}

TEST(Threads, RepeatedFramesAreIdentical) {
  const scene::Scene s = litSphere(64, 64);
  SoftwareRenderer r;
  scene::RenderOptions o;
  o.threads = 2;
  r.prepare(s, o);
  const core::Image a = r.render(), b = r.render();
  EXPECT_EQ(a.rgba, b.rgba);
}

TEST(Oracle, FloatWithinSmallBoundOfDouble) {
  const scene::Scene s = litSphere(128, 128);
  for (scene::Shading sh : {scene::Shading::Phong, scene::Shading::Gouraud, scene::Shading::Flat}) {
    scene::RenderOptions o;
    o.shading = sh;
    const core::Image f = renderScene(s, o, Precision::Float);
    const core::Image d = renderScene(s, o, Precision::Double);
    ASSERT_EQ(f.primitive, d.primitive);  // same coverage and visibility
    float worst = 0;
    for (std::size_t i = 0; i < f.rgba.size(); ++i)
      worst = std::max(worst, std::abs(f.rgba[i] - d.rgba[i]));
    EXPECT_LT(worst, 2e-5f) << "shading " << static_cast<int>(sh);
    EXPECT_GT(worst, 0.0f) << "float and double should not agree to the bit everywhere";
  }
}

}  // namespace
}  // namespace phongdiff::software
