// Near/far clipping and the guard band, through the whole renderer.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "Clipper.hpp"
#include "TestScenes.hpp"

namespace phongdiff::software {
namespace {

using test::addObject;
using test::makeScene;
using test::renderScene;

// Area in pixels of polygon `eye` (eye-space points) clipped at z <= -near, projected
// with the scene's camera and clipped to the image: done independently in double.
double visibleArea(const scene::Scene& s, std::vector<glm::dvec3> poly) {
  const double n = s.camera.near;
  std::vector<glm::dvec3> clipped;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const glm::dvec3 a = poly[i], b = poly[(i + 1) % poly.size()];
    const double da = -n - a.z, db = -n - b.z;  // >= 0 in front of the near plane
    if (da >= 0) clipped.push_back(a);
    if ((da >= 0) != (db >= 0)) clipped.push_back(a + (b - a) * (da / (da - db)));
  }
  const glm::dmat4 proj = s.camera.projection();
  std::vector<glm::dvec2> win;
  for (const glm::dvec3& p : clipped) {
    const glm::dvec4 c = proj * glm::dvec4(p, 1.0);
    win.push_back(
        {(c.x / c.w * 0.5 + 0.5) * s.image.width, (c.y / c.w * 0.5 + 0.5) * s.image.height});
  }
  // Clip to the image rectangle (Sutherland-Hodgman in 2D).
  auto clip2 = [](std::vector<glm::dvec2> in, int axis, double v, bool keepBelow) {
    std::vector<glm::dvec2> out;
    for (std::size_t i = 0; i < in.size(); ++i) {
      const glm::dvec2 a = in[i], b = in[(i + 1) % in.size()];
      const double da = keepBelow ? v - a[axis] : a[axis] - v;
      const double db = keepBelow ? v - b[axis] : b[axis] - v;
      if (da >= 0) out.push_back(a);
      if ((da >= 0) != (db >= 0)) out.push_back(a + (b - a) * (da / (da - db)));
    }
    return out;
  };
  win = clip2(win, 0, 0.0, false);
  win = clip2(win, 0, s.image.width, true);
  win = clip2(win, 1, 0.0, false);
  win = clip2(win, 1, s.image.height, true);
  double area = 0;
  for (std::size_t i = 0; i < win.size(); ++i) {
    const glm::dvec2 a = win[i], b = win[(i + 1) % win.size()];
    area += a.x * b.y - a.y * b.x;
  }
  return std::abs(area) / 2;
}

TEST(Clipping, TriangleCrossingNearPlane) {
  scene::Scene s = makeScene(200, 160);
  // A floor triangle from behind the eye (z = 5) to far in front (z = -30).
  const std::vector<glm::dvec3> tri{{-3, -1, 5}, {4, -1, 5}, {0.5, -1, -30}};
  addObject(s, tri, {{0, 1, 2}});
  const core::Image im = renderScene(s);
  EXPECT_FALSE(test::anyNaN(im));
  const double area = visibleArea(s, tri);
  ASSERT_GT(area, 5000.0);
  // Pixel counting is exact up to the pixels the boundary passes through.
  EXPECT_NEAR(test::covered(im), area, 0.01 * area + 200);
}

// Vertices behind the eye are outside the x/y planes too, which draw clips first; its
// screen-space t for noperspective varyings is then non-finite (llvmpipe shows NaN).
TEST(Clipping, TriangleCrossingNearPlaneHasNoNaNInAnyMode) {
  scene::Scene s = makeScene(100, 100);
  s.lights.push_back({{0, 5, 0}, {1, 1, 1}, std::nullopt});
  scene::Material m;
  addObject(s, {{-3, -1, 5}, {4, -1, 5}, {0.5, -1, -30}}, {{0, 1, 2}}, {}, m);
  for (scene::Shading sh : {scene::Shading::Gouraud, scene::Shading::Phong, scene::Shading::Flat})
    for (scene::Interpolation in :
         {scene::Interpolation::Perspective, scene::Interpolation::Affine}) {
      scene::RenderOptions o;
      o.shading = sh;
      o.interpolation = in;
      const core::Image im = renderScene(s, o);
      EXPECT_FALSE(test::anyNaN(im));
      EXPECT_GT(test::covered(im), 1000);
    }
}

TEST(Clipping, TriangleBehindTheEyeDrawsNothing) {
  scene::Scene s = makeScene(64, 64);
  addObject(s, {{-1, -1, 2}, {1, -1, 2}, {0, 1, 3}}, {{0, 1, 2}});
  const core::Image im = renderScene(s);
  EXPECT_EQ(test::covered(im), 0);
  for (std::int32_t p : im.primitive) ASSERT_EQ(p, -1);
  EXPECT_FLOAT_EQ(im.pixel(10, 10)[0], 0.25f);  // background
}

TEST(Clipping, TriangleBeyondTheFarPlaneDrawsNothing) {
  scene::Scene s = makeScene(64, 64);
  addObject(s, {{-100, -100, -150}, {100, -100, -150}, {0, 100, -150}}, {{0, 1, 2}});
  EXPECT_EQ(test::covered(renderScene(s)), 0);
}

TEST(Clipping, HugeTriangleIsClippedToTheFrustumAndCoversTheScreen) {
  scene::Scene s = makeScene(64, 64);
  // Window coordinates of order 1e9 pixels: clipped against the x/y planes first.
  addObject(s, {{-1e7, -1e7, -1}, {1e7, -1e7, -1}, {0, 1e7, -1}}, {{0, 1, 2}});
  const core::Image im = renderScene(s);
  EXPECT_EQ(test::covered(im), 64 * 64);
  EXPECT_FALSE(test::anyNaN(im));
}

TEST(Clipping, PolygonAgainstNearPlaneKeepsInsidePartWithLinearAttributes) {
  std::array<ClipVertex<float>, kMaxClipVertices> poly{};
  poly[0].clip = poly[0].clipT = {0, 0, -2, 1};  // outside: z < -w
  poly[1].clip = poly[1].clipT = {0, 0, 0, 1};
  poly[2].clip = poly[2].clipT = {1, 0, 0, 1};
  poly[0].attr[0] = glm::vec3(0);
  poly[1].attr[0] = glm::vec3(1);
  poly[2].attr[0] = glm::vec3(1);
  const int n = clipPolygon(poly, 3, kClipNear, false);
  ASSERT_EQ(n, 4);  // one vertex cut off: a quad
  for (int i = 0; i < n; ++i) {
    EXPECT_GE(poly[i].clip.z + poly[i].clip.w, -1e-6f);
    if (poly[i].clip.z < -0.5f) {
      EXPECT_NEAR(poly[i].attr[0].x, 0.5f, 1e-6f);  // halfway
    }
  }
}

}  // namespace
}  // namespace phongdiff::software

namespace phongdiff::software {
namespace {

// draw_pipe_clip.c interpolates a crossing from the vertex nearer the plane. Over a
// few edges, y at the crossing must be the one computed from the nearer vertex, and
// on some of them that differs from interpolating the other way.
TEST(Clipping, CrossingIsInterpolatedFromTheVertexNearerThePlane) {
  int distinguishing = 0;
  for (const bool insideNearer : {true, false})
    for (int k = 0; k < 40; ++k) {
      const float xi = insideNearer ? 0.7f : -2.9f;  // inside of x <= w (w = 1)
      const float xo = insideNearer ? 3.1f : 1.3f;   // outside
      const float yi = 0.1f + 0.013f * k, yo = 0.97f - 0.021f * k;
      const float di = 1.0f - xi, dout = 1.0f - xo;
      const float tNear = insideNearer ? di / (di - dout) : dout / (dout - di);
      const float tFar = insideNearer ? dout / (dout - di) : di / (di - dout);
      const float nearY = insideNearer ? yi : yo, farY = insideNearer ? yo : yi;
      const float fromNear = nearY + tNear * (farY - nearY);
      const float fromFar = farY + tFar * (nearY - farY);
      std::array<ClipVertex<float>, kMaxClipVertices> poly{};
      poly[0].clip = poly[0].clipT = {xi, yi, 0, 1};
      poly[1].clip = poly[1].clipT = {xo, yo, 0, 1};
      poly[2].clip = poly[2].clipT = {xi, -0.5f, 0, 1};
      ASSERT_EQ(outcode(poly[1].clip), kClipRight);
      ASSERT_EQ(clipPolygon(poly, 3, kClipRight, false), 4);
      EXPECT_EQ(poly[1].clip.y, fromNear) << "inside nearer: " << insideNearer << ", k " << k;
      distinguishing += fromNear != fromFar;
    }
  EXPECT_GT(distinguishing, 0) << "no edge tells the two directions apart";
}

}  // namespace
}  // namespace phongdiff::software
