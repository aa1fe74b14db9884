// What the GL reference draws: the model's colours, background, alpha, ids, the
// shading variants, and its limits. Expected colours come from scene::phongShade
// in double precision at the point the pixel sees.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <iostream>
#include <stdexcept>

#include "phongdiff/gl_reference/GlRenderer.hpp"
#include "phongdiff/scene/PhongModel.hpp"
#include "support/TestScenes.hpp"

namespace phongdiff::gl_reference {
namespace {

using glm::dvec3;
using ::testing::HasSubstr;

scene::Material shinyMaterial() {
  scene::Material m;
  m.ka = dvec3(0.1, 0.2, 0.3);
  m.kd = dvec3(0.8, 0.6, 0.4);
  m.ks = dvec3(0.5);
  m.n = 8.0;
  return m;
}

scene::Scene litTriangleScene() {
  scene::Scene s = test::emptyScene(32, 32);
  s.lights.push_back({dvec3(1, 2, 4), dvec3(0.9, 0.8, 0.7), std::nullopt});
  // Tilted so that the diffuse and specular terms vary over the triangle.
  test::addTriangles(s, {{-1.5, -1.2, -0.5}, {1.5, -1.0, 0.0}, {-0.2, 1.4, 0.3}},
                     dvec3(0.9, 0.7, 0.5), shinyMaterial());
  return s;
}

dvec3 modelAt(const scene::Scene& s, dvec3 p, dvec3 n, dvec3 c, const scene::Terms& terms = {}) {
  const scene::PhongTerms<double> t =
      scene::makePhongTerms<double>(s.objects[0].material, s, terms);
  return scene::phongShade(t, p, n, c, s.camera.eye);
}

TEST(GlRenderer, FlatTriangleHasTheModelColourAtItsCentroid) {
  const scene::Scene s = litTriangleScene();
  const scene::Mesh& m = s.objects[0].mesh;
  const dvec3 centroid = (m.positions[0] + m.positions[1] + m.positions[2]) / 3.0;
  const dvec3 n =
      glm::normalize(glm::cross(m.positions[1] - m.positions[0], m.positions[2] - m.positions[0]));
  const dvec3 expected = modelAt(s, centroid, n, m.colors[0]);
  GlRenderer r;
  scene::RenderOptions options;
  options.shading = scene::Shading::Flat;
  r.prepare(s, options);
  const core::Image image = r.render();
  int covered = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const float* c = image.pixel(x, y);
      if (c[3] == 0.0f) continue;
      ++covered;
      EXPECT_EQ(c[3], 1.0f);
      EXPECT_EQ(test::triangleAt(image, {x, y}), 0);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], expected[k], 1e-5) << x << "," << y;
    }
  }
  EXPECT_GT(covered, 100);
}

TEST(GlRenderer, PhongPixelsHaveTheModelColourOfTheSurfacePoint) {
  const scene::Scene s = litTriangleScene();
  const scene::Mesh& m = s.objects[0].mesh;
  GlRenderer r;
  r.prepare(s, {});  // phong, perspective-correct
  const core::Image image = r.render();
  const dvec3 n = m.normals[0];  // flat triangle: all three vertex normals equal
  for (const dvec3 q : {dvec3(0, 0, 0), dvec3(-0.5, -0.5, 0), dvec3(0.5, -0.6, 0)}) {
    const glm::ivec2 px = test::pixelOf(s, q);
    const dvec3 p = test::pointUnderPixel(s, px, m.positions[0], n);
    const dvec3 expected = modelAt(s, p, n, m.colors[0]);
    const float* c = test::at(image, px);
    ASSERT_EQ(c[3], 1.0f) << px.x << "," << px.y;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], expected[k], 1e-5) << px.x << "," << px.y;
  }
}

TEST(GlRenderer, BackgroundHasSceneColourAlphaZeroAndNoTriangle) {
  const scene::Scene s = litTriangleScene();
  GlRenderer r;
  r.prepare(s, {});
  const core::Image image = r.render();
  for (const glm::ivec2 px : {glm::ivec2(0, 0), glm::ivec2(31, 0), glm::ivec2(0, 31)}) {
    const float* c = test::at(image, px);
    EXPECT_EQ(c[0], 0.25f);
    EXPECT_EQ(c[1], 0.5f);
    EXPECT_EQ(c[2], 0.75f);
    EXPECT_EQ(c[3], 0.0f);
    EXPECT_EQ(test::triangleAt(image, px), -1);
  }
}

TEST(GlRenderer, TriangleIdsCountOverObjectsInSceneOrder) {
  scene::Scene s = test::emptyScene(64, 64);
  // Object 0: two triangles (left, right); object 1: one triangle (top).
  test::addTriangles(
      s, {{-2, -1.5, 0}, {-0.5, -1.5, 0}, {-1.2, 0, 0}, {0.5, -1.5, 0}, {2, -1.5, 0}, {1.2, 0, 0}},
      dvec3(1));
  test::addTriangles(s, {{-0.7, 0.5, 0}, {0.7, 0.5, 0}, {0, 1.8, 0}}, dvec3(1));
  GlRenderer r;
  r.prepare(s, {});
  const core::Image image = r.render();
  EXPECT_EQ(test::triangleAt(image, test::pixelOf(s, {-1.2, -1, 0})), 0);
  EXPECT_EQ(test::triangleAt(image, test::pixelOf(s, {1.2, -1, 0})), 1);
  EXPECT_EQ(test::triangleAt(image, test::pixelOf(s, {0, 1, 0})), 2);
  EXPECT_EQ(test::triangleAt(image, test::pixelOf(s, {0, -1, 0})), -1);
}

TEST(GlRenderer, BothWindingsAreDrawn) {
  scene::Scene s = test::emptyScene(64, 64);
  test::addTriangles(s,
                     {{-2, -1, 0},
                      {-0.5, -1, 0},
                      {-1.2, 1, 0},  // counter-clockwise
                      {0.5, -1, 0},
                      {1.2, 1, 0},
                      {2, -1, 0}},  // clockwise
                     dvec3(1));
  GlRenderer r;
  r.prepare(s, {});
  const core::Image image = r.render();
  EXPECT_EQ(test::at(image, test::pixelOf(s, {-1.2, -0.5, 0}))[3], 1.0f);
  EXPECT_EQ(test::at(image, test::pixelOf(s, {1.2, -0.5, 0}))[3], 1.0f);
  EXPECT_EQ(test::triangleAt(image, test::pixelOf(s, {1.2, -0.5, 0})), 1);
}

// A highlight in the middle of a large square: phong finds it per pixel, gouraud
// only sees the corners' colours. With ambient only both are the same colour.
TEST(GlRenderer, GouraudMissesAHighlightThatPhongFinds) {
  scene::Scene s = test::emptyScene(64, 64);
  s.lights.push_back({dvec3(0, 0, 3), dvec3(1), std::nullopt});
  scene::Material m;
  m.kd = dvec3(0.2);
  m.ks = dvec3(1.0);
  m.n = 40.0;
  test::addTriangles(s, {{-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, -2, 0}, {2, 2, 0}, {-2, 2, 0}},
                     dvec3(1), m);
  const glm::ivec2 centre = test::pixelOf(s, {0.01, 0.01, 0});
  const auto renderWith = [&](scene::Shading shading, scene::Terms terms) {
    GlRenderer r;
    scene::RenderOptions options;
    options.shading = shading;
    options.terms = terms;
    r.prepare(s, options);
    return r.render();
  };
  const core::Image phong = renderWith(scene::Shading::Phong, {});
  const core::Image gouraud = renderWith(scene::Shading::Gouraud, {});
  EXPECT_GT(test::at(phong, centre)[0], 0.9f);  // specular ~1 right under the light
  EXPECT_LT(test::at(gouraud, centre)[0], 0.5f);
  const scene::Terms ambientOnly{true, false, false};
  const core::Image pa = renderWith(scene::Shading::Phong, ambientOnly);
  const core::Image ga = renderWith(scene::Shading::Gouraud, ambientOnly);
  for (std::size_t i = 0; i < pa.rgba.size(); ++i) ASSERT_NEAR(pa.rgba[i], ga.rgba[i], 1e-6f) << i;
}

// Colours varying along a triangle tilted in depth: perspective-correct and affine
// interpolation agree at the vertices' colours but not in between.
TEST(GlRenderer, AffineInterpolationDiffersFromPerspectiveOnATiltedTriangle) {
  scene::Scene s = test::emptyScene(64, 64);
  s.objects.clear();
  scene::Object o;
  o.mesh.positions = {{-1.5, -1, 2}, {1.5, -1, 2}, {0, 1.5, -6}};
  o.mesh.colors = {{1, 0, 0}, {1, 0, 0}, {0, 0, 1}};
  o.mesh.triangles = {{0, 1, 2}};
  o.mesh.normals.assign(3, dvec3(0, 0, 1));
  o.material.ka = dvec3(1.0);
  s.ambient = dvec3(1.0);  // ambient only: the colour is the interpolated vertex colour
  s.objects.push_back(o);
  const auto renderWith = [&](scene::Interpolation interpolation) {
    GlRenderer r;
    scene::RenderOptions options;
    options.shading = scene::Shading::Gouraud;
    options.terms = {true, false, false};
    options.interpolation = interpolation;
    r.prepare(s, options);
    return r.render();
  };
  const core::Image perspective = renderWith(scene::Interpolation::Perspective);
  const core::Image affine = renderWith(scene::Interpolation::Affine);
  // Halfway up the screen between the near edge and the far apex.
  const glm::ivec2 bottom = test::pixelOf(s, {0, -1, 2});
  const glm::ivec2 top = test::pixelOf(s, {0, 1.5, -6});
  const glm::ivec2 mid(32, (bottom.y + top.y) / 2);
  const float* p = test::at(perspective, mid);
  const float* a = test::at(affine, mid);
  ASSERT_EQ(p[3], 1.0f);
  ASSERT_EQ(a[3], 1.0f);
  // Perspective: the far apex covers half the screen but little of the surface, so
  // the colour there is still mostly the near (red) one; affine is halfway.
  EXPECT_GT(p[0], a[0] + 0.2f);
  EXPECT_NEAR(a[0], 0.5f, 0.1f);
}

// The loader refuses such a scene first (limits::kMaxLights); a scene built in code
// still is refused, not silently truncated, and as misuse (exit 4), not as "GL cannot
// run here" (GlError, exit 3): the software renderer's misuse is std::logic_error too.
TEST(GlRenderer, MoreLightsThanTheShadersHoldIsMisuse) {
  scene::Scene s = litTriangleScene();
  s.lights.assign(GlRenderer::maxLights() + 1, {dvec3(0, 0, 3), dvec3(0.1), std::nullopt});
  GlRenderer r;
  try {
    r.prepare(s, {});
    FAIL() << "1025 lights must be refused";
  } catch (const GlError& e) {
    FAIL() << "misuse reported as GL unavailable: " << e.what();
  } catch (const std::logic_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("at most 1024 lights"));
  }
  s.lights.resize(GlRenderer::maxLights());
  EXPECT_NO_THROW(r.prepare(s, {}));
}

// The lights' std140 block (3 vec4 arrays of kMaxLights) fits llvmpipe's block size;
// GL 3.3 promises only 16 KiB, which would hold 341 lights.
TEST(GlRenderer, UniformBlockSizeHoldsTheLightLimit) {
  const GlRenderer r;
  EXPECT_EQ(GlRenderer::maxLights(), scene::limits::kMaxLights);
  EXPECT_GE(r.maxUniformBlockBytes(), 3 * 16 * scene::limits::kMaxLights);
  RecordProperty("GL_MAX_UNIFORM_BLOCK_SIZE", r.maxUniformBlockBytes());
  std::cout << "GL_MAX_UNIFORM_BLOCK_SIZE " << r.maxUniformBlockBytes() << "\n";
}

// A GlError would say "GL cannot run here"; each of these is a caller's bug.
TEST(GlRenderer, RenderOrExplainBeforePrepareIsMisuse) {
  GlRenderer r;
  EXPECT_THROW(r.render(), std::logic_error);
  EXPECT_THROW((void)r.explain(litTriangleScene(), 0, 0), std::logic_error);
  try {
    r.render();
  } catch (const GlError&) {
    FAIL() << "misuse reported as GL unavailable";
  } catch (const std::logic_error&) {
  }
}

TEST(GlRenderer, AMistakeOfTheModelRulesIsMisuse) {
  // diagnose asks only the software renderer for mistakes.
  scene::RenderOptions o;
  o.model.clamp = false;
  GlRenderer r;
  EXPECT_THROW(r.prepare(litTriangleScene(), o), std::logic_error);
  EXPECT_NO_THROW(r.prepare(litTriangleScene(), {}));
}

TEST(GlRenderer, AMeshWithoutNormalsIsMisuse) {
  // The loader always gives them (scene::computeVertexNormals).
  scene::Scene s = litTriangleScene();
  s.objects[0].mesh.normals.clear();
  GlRenderer r;
  try {
    r.prepare(s, {});
    FAIL() << "a mesh without normals must be refused";
  } catch (const GlError& e) {
    FAIL() << "misuse reported as GL unavailable: " << e.what();
  } catch (const std::logic_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("0 normals for 3 positions"));
  }
}

}  // namespace
}  // namespace phongdiff::gl_reference
