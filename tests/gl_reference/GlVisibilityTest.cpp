// Visibility: the depth buffer keeps the nearer surface whatever the draw order;
// painter visibility draws scene::painterOrder with no depth test (last drawn wins).
#include <gtest/gtest.h>

#include "phongdiff/gl_reference/GlRenderer.hpp"
#include "phongdiff/scene/PainterOrder.hpp"
#include "support/TestScenes.hpp"

namespace phongdiff::gl_reference {
namespace {

using glm::dvec3;

core::Image renderScene(const scene::Scene& s, scene::Visibility visibility) {
  GlRenderer r;
  scene::RenderOptions options;
  options.visibility = visibility;
  r.prepare(s, options);
  return r.render();
}

TEST(GlVisibility, DepthTestKeepsTheNearerTriangleInEitherOrder) {
  const std::vector<dvec3> nearTri = {{-1, -1, 1}, {1, -1, 1}, {0, 1, 1}};
  const std::vector<dvec3> farTri = {{-1.5, -1.2, -1}, {1.5, -1.2, -1}, {0, 1.2, -1}};
  for (bool nearFirst : {true, false}) {
    scene::Scene s = test::emptyScene(32, 32);
    test::addTriangles(s, nearFirst ? nearTri : farTri, dvec3(1, 0, 0));
    test::addTriangles(s, nearFirst ? farTri : nearTri, dvec3(0, 1, 0));
    const core::Image image = renderScene(s, scene::Visibility::ZBuffer);
    const glm::ivec2 centre = test::pixelOf(s, {0, 0, 0});
    EXPECT_EQ(test::triangleAt(image, centre), nearFirst ? 0 : 1);
    EXPECT_EQ(test::at(image, centre)[0] > 0.0f, nearFirst);  // red is the near one
  }
}

// Triangle 0 leans towards the eye far from the overlap, so its mean depth is nearer
// than triangle 1's, but where they overlap it is behind triangle 1.
TEST(GlVisibility, PainterDrawsInPainterOrderWithoutDepthTest) {
  scene::Scene s = test::emptyScene(64, 64);
  test::addTriangles(s, {{-1, -0.5, -1}, {1, -0.5, -1}, {0, 3, 4}}, dvec3(1, 0, 0));
  test::addTriangles(s, {{-0.5, -0.5, 0}, {0.5, -0.5, 0}, {0, 0.5, 0}}, dvec3(0, 1, 0));
  const std::vector<scene::TriangleRef> order = scene::painterOrder(s);
  ASSERT_EQ(order.size(), 2u);
  ASSERT_EQ(order.back().object, 0u);  // drawn last
  const glm::ivec2 px = test::pixelOf(s, {0, -0.3, 0});
  const core::Image zbuffer = renderScene(s, scene::Visibility::ZBuffer);
  const core::Image painter = renderScene(s, scene::Visibility::Painter);
  EXPECT_EQ(test::triangleAt(zbuffer, px), 1);
  EXPECT_EQ(test::triangleAt(painter, px), 0);
  // Where only one triangle covers a pixel both agree, with the original ids.
  const glm::ivec2 onlyFirst = test::pixelOf(s, {0.8, -0.45, -0.95});
  EXPECT_EQ(test::triangleAt(zbuffer, onlyFirst), 0);
  EXPECT_EQ(test::triangleAt(painter, onlyFirst), 0);
}

// Many interleaved objects: the painter image equals drawing the triangles one at a
// time in painter order, each overwriting what it covers.
TEST(GlVisibility, PainterIdsFollowPainterOrderAcrossObjects) {
  scene::Scene s = test::emptyScene(48, 48);
  for (int i = 0; i < 6; ++i) {
    const double z = (i % 3) * 0.4 - 0.4;  // objects interleave in depth
    const double x = (i - 2.5) * 0.25;
    test::addTriangles(s,
                       {{x - 1, -1, z},
                        {x + 1, -1, z + 0.05},
                        {x, 1, z},
                        {x - 0.8, -0.2, z + 0.1},
                        {x + 0.9, -0.1, z + 0.1},
                        {x, 1.2, z + 0.1}},
                       dvec3(1));
  }
  const std::vector<scene::TriangleRef> order = scene::painterOrder(s);
  std::vector<int> firstId(s.objects.size());
  for (std::size_t o = 1; o < s.objects.size(); ++o) {
    firstId[o] = firstId[o - 1] + static_cast<int>(s.objects[o - 1].mesh.triangles.size());
  }
  // Expected: per pixel the last triangle in painter order that covers it alone.
  std::vector<int> expected(48 * 48, -1);
  for (const scene::TriangleRef& ref : order) {
    scene::Scene one = s;
    one.objects = {s.objects[ref.object]};
    one.objects[0].mesh.triangles = {s.objects[ref.object].mesh.triangles[ref.triangle]};
    const core::Image alone = renderScene(one, scene::Visibility::ZBuffer);
    for (std::size_t i = 0; i < expected.size(); ++i) {
      if (alone.primitive[i] == 0) expected[i] = firstId[ref.object] + int(ref.triangle);
    }
  }
  const core::Image painter = renderScene(s, scene::Visibility::Painter);
  EXPECT_EQ(painter.primitive, expected);
  const core::Image zbuffer = renderScene(s, scene::Visibility::ZBuffer);
  EXPECT_NE(zbuffer.primitive, expected);  // the scene is built so that they differ
}

}  // namespace
}  // namespace phongdiff::gl_reference
