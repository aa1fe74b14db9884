// Gouraud, phong and flat on one triangle against values computed directly from the
// model (PhongModel.hpp in double), and perspective-correct against affine interpolation.
#include <gtest/gtest.h>

#include "TestScenes.hpp"
#include "phongdiff/scene/PhongModel.hpp"

namespace phongdiff::software {
namespace {

using test::makeScene;
using test::renderScene;

constexpr int kSize = 100;
constexpr double kDepth = 2.0;  // the triangle lies in z = -2, facing the eye

// World point on z = -kDepth seen through the centre of GL pixel (px, py).
glm::dvec3 worldAt(const scene::Scene& s, int px, int py) {
  const double nx = (px + 0.5) / (0.5 * s.image.width) - 1.0;
  const double ny = (py + 0.5) / (0.5 * s.image.height) - 1.0;
  const double tx = s.camera.right / s.camera.near, ty = s.camera.top / s.camera.near;
  return {nx * tx * kDepth, ny * ty * kDepth, -kDepth};
}

glm::dvec3 barycentric(const std::vector<glm::dvec3>& t, glm::dvec3 p) {
  const glm::dvec3 n = glm::cross(t[1] - t[0], t[2] - t[0]);
  const double a = glm::dot(n, n);
  return {glm::dot(glm::cross(t[2] - t[1], p - t[1]), n) / a,
          glm::dot(glm::cross(t[0] - t[2], p - t[2]), n) / a,
          glm::dot(glm::cross(t[1] - t[0], p - t[0]), n) / a};
}

struct LitTriangle {
  scene::Scene s = makeScene(kSize, kSize);
  std::vector<glm::dvec3> p{{-1.5, -1.2, -kDepth}, {1.4, -1.0, -kDepth}, {-0.2, 1.6, -kDepth}};
  std::vector<glm::dvec3> c{{1, 0.2, 0.1}, {0.1, 0.9, 0.3}, {0.2, 0.3, 1}};
  std::vector<glm::dvec3> n;
  scene::PhongTerms<double> terms;

  LitTriangle() {
    s.ambient = glm::dvec3(0.3);
    s.lights.push_back({{1, 2, 1}, {0.9, 0.8, 0.7}, std::nullopt});
    scene::Material m;
    m.ka = glm::dvec3(0.2);
    m.kd = glm::dvec3(0.6, 0.5, 0.4);
    m.ks = glm::dvec3(0.5);
    m.n = 8;
    test::addObject(s, p, {{0, 1, 2}}, c, m);
    // Tilted vertex normals, so that phong differs from flat and gouraud.
    n = {glm::normalize(glm::dvec3(-0.4, -0.2, 1)), glm::normalize(glm::dvec3(0.5, -0.1, 1)),
         glm::normalize(glm::dvec3(0.0, 0.6, 1))};
    s.objects[0].mesh.normals = n;
    terms = scene::makePhongTerms<double>(m, s, scene::Terms{});
  }
  glm::dvec3 shade(glm::dvec3 pos, glm::dvec3 nrm, glm::dvec3 col) const {
    return scene::phongShade(terms, pos, nrm, col, s.camera.eye);
  }
};

void expectPixel(const core::Image& im, int px, int py, glm::dvec3 want, double tol) {
  const float* v = im.pixel(px, im.height - 1 - py);
  EXPECT_NEAR(v[0], want.r, tol) << px << "," << py;
  EXPECT_NEAR(v[1], want.g, tol) << px << "," << py;
  EXPECT_NEAR(v[2], want.b, tol) << px << "," << py;
  EXPECT_EQ(v[3], 1.0f);
}

const int kPixels[][2] = {{50, 50}, {30, 35}, {65, 40}, {48, 70}};

TEST(Shading, GouraudInterpolatesLitVertexColours) {
  LitTriangle t;
  scene::RenderOptions o;
  o.shading = scene::Shading::Gouraud;
  const core::Image im = renderScene(t.s, o);
  for (auto [px, py] : kPixels) {
    const glm::dvec3 b = barycentric(t.p, worldAt(t.s, px, py));
    const glm::dvec3 want = b.x * t.shade(t.p[0], t.n[0], t.c[0]) +
                            b.y * t.shade(t.p[1], t.n[1], t.c[1]) +
                            b.z * t.shade(t.p[2], t.n[2], t.c[2]);
    expectPixel(im, px, py, want, 5e-4);
  }
}

TEST(Shading, PhongEvaluatesModelAtInterpolatedPointAndNormal) {
  LitTriangle t;
  const core::Image im = renderScene(t.s);  // phong is the default
  for (auto [px, py] : kPixels) {
    const glm::dvec3 b = barycentric(t.p, worldAt(t.s, px, py));
    const glm::dvec3 pos = b.x * t.p[0] + b.y * t.p[1] + b.z * t.p[2];
    const glm::dvec3 nrm = glm::normalize(b.x * t.n[0] + b.y * t.n[1] + b.z * t.n[2]);
    const glm::dvec3 col = b.x * t.c[0] + b.y * t.c[1] + b.z * t.c[2];
    expectPixel(im, px, py, t.shade(pos, nrm, col), 5e-4);
  }
}

TEST(Shading, FlatUsesCentroidFaceNormalAndMeanColour) {
  LitTriangle t;
  scene::RenderOptions o;
  o.shading = scene::Shading::Flat;
  const core::Image im = renderScene(t.s, o);
  const glm::dvec3 centroid = (t.p[0] + t.p[1] + t.p[2]) / 3.0;
  const glm::dvec3 face = glm::normalize(glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]));
  const glm::dvec3 want = t.shade(centroid, face, (t.c[0] + t.c[1] + t.c[2]) / 3.0);
  for (auto [px, py] : kPixels) expectPixel(im, px, py, want, 1e-6);
}

TEST(Shading, TermSelectionSwitchesWholeTerms) {
  LitTriangle t;
  scene::RenderOptions o;
  o.shading = scene::Shading::Flat;
  o.terms = {true, false, false};
  const core::Image im = renderScene(t.s, o);
  const glm::dvec3 mean = (t.c[0] + t.c[1] + t.c[2]) / 3.0;
  expectPixel(im, 50, 50, 0.2 * 0.3 * mean, 1e-6);  // ka * Ia * c only
}

// A floor quad y = -1 from z = -1.5 (red 1) to z = -6 (red 0). The true colour at a
// pixel is linear in the z where its ray meets the floor.
TEST(Interpolation, PerspectiveMatchesAnalyticAndAffineDiffers) {
  scene::Scene s = makeScene(kSize, kSize);
  test::addObject(s, {{-1, -1, -1.5}, {1, -1, -1.5}, {1, -1, -6}, {-1, -1, -6}},
                  {{0, 1, 2}, {0, 2, 3}}, {{1, 0.5, 0}, {1, 0.5, 0}, {0, 0.5, 0}, {0, 0.5, 0}});
  scene::RenderOptions o;
  o.shading = scene::Shading::Gouraud;
  const core::Image persp = renderScene(s, o);
  o.interpolation = scene::Interpolation::Affine;
  const core::Image affine = renderScene(s, o);
  const double ty = s.camera.top / s.camera.near;
  for (int py : {20, 30, 38}) {
    const int px = 50;
    const double ny = (py + 0.5) / 50.0 - 1.0;
    const double z = -1.0 / (-ny * ty);  // the ray (.., ny ty, -1) meets y = -1 at this z
    const double want = (z + 6.0) / 4.5;
    const float got = persp.pixel(px, kSize - 1 - py)[0];
    EXPECT_NEAR(got, want, 2e-3) << "row " << py;
    EXPECT_NEAR(persp.pixel(px, kSize - 1 - py)[1], 0.5, 1e-6);
    EXPECT_GT(std::abs(affine.pixel(px, kSize - 1 - py)[0] - want), 0.02) << "row " << py;
  }
}

}  // namespace
}  // namespace phongdiff::software
