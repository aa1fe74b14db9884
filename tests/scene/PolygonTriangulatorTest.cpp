#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "PolygonCoverage.hpp"
#include "phongdiff/scene/PolygonTriangulator.hpp"

namespace phongdiff::scene {
namespace {

using test::coverageProblem;

// A polygon given in 2D, placed in a tilted plane away from the origin, so that the
// triangulator has to find the plane itself.
struct Polygon {
  std::vector<glm::dvec2> flat;    // per vertex
  std::vector<unsigned> outline;   // vertex indices, in order
  std::vector<glm::dvec3> placed;  // per vertex, in 3D

  explicit Polygon(std::vector<glm::dvec2> points) : flat(std::move(points)) {
    for (unsigned i = 0; i < flat.size(); ++i) outline.push_back(i);
    place();
  }
  Polygon(std::vector<glm::dvec2> points, std::vector<unsigned> order)
      : flat(std::move(points)), outline(std::move(order)) {
    place();
  }
  void place() {
    const glm::dvec3 u = glm::normalize(glm::dvec3(0.8, 0.1, -0.3));
    const glm::dvec3 v = glm::normalize(glm::cross(glm::dvec3(0.2, 0.4, 0.9), u));
    const glm::dvec3 origin(12.5, -3.0, 40.0);
    placed.clear();
    for (const glm::dvec2 p : flat) placed.push_back(origin + p.x * u + p.y * v);
  }
};

struct Result {
  std::vector<glm::uvec3> triangles;
  ImportSummary summary;
};

Result triangulate(const Polygon& polygon) {
  PolygonTriangulator t;
  Result r;
  t.triangulate(polygon.placed, polygon.outline, r.triangles, r.summary);
  return r;
}

std::vector<glm::dvec2> star(int points, double inner, double outer, double turn = 0.0) {
  std::vector<glm::dvec2> p;
  for (int k = 0; k < 2 * points; ++k) {
    const double a = turn + std::numbers::pi * k / points;
    const double r = k % 2 == 0 ? outer : inner;
    p.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return p;
}

TEST(PolygonTriangulator, ConvexPolygonGivesTheFanAroundItsFirstCorner) {
  const Polygon hexagon({{2, 0}, {1, 1.7}, {-1, 1.7}, {-2, 0}, {-1, -1.7}, {1, -1.7}});
  const Result r = triangulate(hexagon);
  ASSERT_EQ(r.triangles.size(), 4u);
  for (unsigned k = 0; k < 4; ++k) EXPECT_EQ(r.triangles[k], glm::uvec3(0, k + 1, k + 2));
  EXPECT_EQ(r.summary.polygons, 1u);
  EXPECT_EQ(r.summary.fallbacks, 0u);
  EXPECT_EQ(coverageProblem(hexagon.flat, hexagon.outline, r.triangles), "");
}

TEST(PolygonTriangulator, ConcaveQuadIsCutAtItsReflexCorner) {
  // A dart: the fan around corner 0 would fold over corner 2.
  const Polygon dart({{0, 0}, {2, -1}, {0.5, 0}, {2, 1}});
  const Result r = triangulate(dart);
  ASSERT_EQ(r.triangles.size(), 2u);
  EXPECT_EQ(coverageProblem(dart.flat, dart.outline, r.triangles), "");
  for (const glm::uvec3 t : r.triangles)  // the diagonal runs from the reflex corner 2
    EXPECT_TRUE(t.x == 2 || t.y == 2 || t.z == 2);
}

TEST(PolygonTriangulator, ConcavePolygonIsCoveredExactlyOnce) {
  // An arrow, a comb and a spiral-ish outline.
  const std::vector<std::vector<glm::dvec2>> shapes = {
      {{0, 0}, {4, 0}, {4, -1}, {6, 1}, {4, 3}, {4, 2}, {0, 2}},
      {{0, 0},
       {7, 0},
       {7, 3},
       {6, 3},
       {6, 1},
       {5, 1},
       {5, 3},
       {4, 3},
       {4, 1},
       {3, 1},
       {3, 3},
       {2, 3},
       {2, 1},
       {1, 1},
       {1, 3},
       {0, 3}},
      {{0, 0},
       {5, 0},
       {5, 5},
       {1, 5},
       {1, 2},
       {3, 2},
       {3, 3},
       {2, 3},
       {2, 4},
       {4, 4},
       {4, 1},
       {0, 1}},
  };
  for (const auto& shape : shapes) {
    const Polygon p(shape);
    const Result r = triangulate(p);
    EXPECT_EQ(r.triangles.size(), shape.size() - 2);
    EXPECT_EQ(coverageProblem(p.flat, p.outline, r.triangles), "") << shape.size() << " corners";
    EXPECT_EQ(r.summary.fallbacks, 0u);
  }
}

TEST(PolygonTriangulator, StarIsCoveredExactlyOnce) {
  for (const int points : {3, 5, 8, 40}) {
    const Polygon p(star(points, 0.35, 1.0, 0.1));
    const Result r = triangulate(p);
    EXPECT_EQ(r.triangles.size(), p.flat.size() - 2);
    EXPECT_EQ(coverageProblem(p.flat, p.outline, r.triangles), "") << points << " points";
  }
}

// A square with a square hole, the hole bridged to the outline along one edge that the
// outline runs in and back: o0 o1 o2 o3 o0 h0 h3 h2 h1 h0.
Polygon bridgedSquare(bool sameIndices) {
  std::vector<glm::dvec2> v = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {1, 3}, {3, 3}, {3, 1}};
  std::vector<unsigned> outline = {0, 1, 2, 3, 0, 4, 5, 6, 7, 4};
  if (!sameIndices) {  // the two passes through a point are two vertices at one position
    v.push_back(v[0]);
    v.push_back(v[4]);
    outline = {0, 1, 2, 3, 8, 4, 5, 6, 7, 9};
  }
  return Polygon(v, outline);
}

TEST(PolygonTriangulator, BridgedHoleIsCoveredExactlyOnce) {
  for (const bool same : {true, false}) {
    const Polygon p = bridgedSquare(same);
    const Result r = triangulate(p);
    EXPECT_EQ(coverageProblem(p.flat, p.outline, r.triangles), "")
        << (same ? "one index" : "two indices") << " per bridge end";
    EXPECT_EQ(r.summary.fallbacks, 0u);
    EXPECT_EQ(r.triangles.size(), 8u);  // 10 corners, 2 of them twice: area 16 - 4 in 8
  }
}

// Random star-shaped outlines (random radii at jittered, increasing angles), half of them
// with a random star-shaped hole inside the outline's kernel, bridged along the ray at
// angle 0 where both have a corner.
TEST(PolygonTriangulator, RandomStarShapedPolygonsAndBridgedHolesAreCoveredExactlyOnce) {
  std::mt19937 rng(20);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const bool holed = trial % 2 == 1;
    const int n = (holed ? 10 : 4) + static_cast<int>(unit(rng) * 30);
    std::vector<glm::dvec2> v;
    const auto ring = [&](int count, double lo, double hi) {
      // Neighbours at most 1.8 steps of 2 pi / count apart: with radii >= 2 and
      // count >= 10, every edge of the outline stays beyond 1.69 from the centre.
      std::vector<glm::dvec2> pts;
      const double step = 2 * std::numbers::pi / count;
      for (int k = 0; k < count; ++k) {
        const double a = k == 0 ? 0.0 : step * (k + 0.8 * (unit(rng) - 0.5));
        const double r = lo + (hi - lo) * unit(rng);
        pts.emplace_back(r * std::cos(a), r * std::sin(a));
      }
      return pts;
    };
    const std::vector<glm::dvec2> outer = ring(n, holed ? 2.0 : 0.2, 3.0);
    v = outer;
    std::vector<unsigned> outline;
    for (int k = 0; k < n; ++k) outline.push_back(static_cast<unsigned>(k));
    if (holed) {
      const std::vector<glm::dvec2> hole = ring(3 + static_cast<int>(unit(rng) * 12), 0.5, 1.5);
      outline.push_back(0);  // back to the outline's first corner, then into the hole
      const unsigned first = static_cast<unsigned>(v.size());
      v.insert(v.end(), hole.begin(), hole.end());
      outline.push_back(first);  // the hole clockwise, from its corner at angle 0
      for (std::size_t k = hole.size() - 1; k > 0; --k)
        outline.push_back(first + static_cast<unsigned>(k));
      outline.push_back(first);
    }
    const Polygon p(v, outline);
    const Result r = triangulate(p);
    ASSERT_EQ(coverageProblem(p.flat, p.outline, r.triangles, 1e-8), "")
        << "trial " << trial << ", " << outline.size() << " corners" << (holed ? ", holed" : "");
    EXPECT_EQ(r.summary.fallbacks, 0u) << "trial " << trial;
  }
}

TEST(PolygonTriangulator, TriangleOrderIsStable) {
  const Polygon p = bridgedSquare(true);
  const Result a = triangulate(p);
  const Result b = triangulate(p);
  EXPECT_EQ(a.triangles, b.triangles);
}

TEST(PolygonTriangulator, DegenerateFacesAreDroppedAndCounted) {
  PolygonTriangulator t;
  std::vector<glm::uvec3> out;
  ImportSummary s;
  const std::vector<glm::dvec3> v = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {0, 1, 0}, {3, 3, 3}};
  t.triangulate(v, std::vector<unsigned>{0, 0, 3}, out, s);        // repeated corner
  t.triangulate(v, std::vector<unsigned>{0, 1, 2}, out, s);        // collinear: zero area
  t.triangulate(v, std::vector<unsigned>{0, 1, 2, 4}, out, s);     // collinear polygon
  t.triangulate(v, std::vector<unsigned>{3, 3, 3, 3}, out, s);     // one corner
  t.triangulate(v, std::vector<unsigned>{0, 3, 1, 1, 0}, out, s);  // 0 3 1 once cleaned
  EXPECT_EQ(s.degenerate, 4u);
  EXPECT_EQ(s.polygons, 0u);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0], glm::uvec3(0, 3, 1));
}

TEST(PolygonTriangulator, SelfIntersectingPolygonIsFannedAndCounted) {
  // A bow tie and a pentagram: no simple outline, so the documented fallback, the fan
  // around the first corner.
  for (const Polygon& p :
       {Polygon({{0, 0}, {2, 2}, {2, 0}, {0, 2}}),
        Polygon({{1, 0}, {-0.81, 0.59}, {0.31, -0.95}, {0.31, 0.95}, {-0.81, -0.59}})}) {
    const Result r = triangulate(p);
    EXPECT_EQ(r.summary.fallbacks, 1u);
    ASSERT_EQ(r.triangles.size(), p.flat.size() - 2);
    for (unsigned k = 0; k < r.triangles.size(); ++k)
      EXPECT_EQ(r.triangles[k], glm::uvec3(0, k + 1, k + 2));
  }
}

TEST(PolygonTriangulator, NonPlanarPolygonIsCountedAndTriangulatedInItsBestFitPlane) {
  // An L-shape whose corners rise and fall by a tenth of its size.
  const std::vector<glm::dvec3> v = {{0, 0, 0},   {4, 0, 0.3},  {4, 1, -0.3},
                                     {1, 1, 0.3}, {1, 4, -0.3}, {0, 4, 0.3}};
  PolygonTriangulator t;
  std::vector<glm::uvec3> out;
  ImportSummary s;
  t.triangulate(v, std::vector<unsigned>{0, 1, 2, 3, 4, 5}, out, s);
  EXPECT_EQ(s.nonPlanar, 1u);
  EXPECT_EQ(s.fallbacks, 0u);
  std::vector<glm::dvec2> flat;
  for (const glm::dvec3 p : v) flat.emplace_back(p.x, p.y);
  EXPECT_EQ(coverageProblem(flat, {0, 1, 2, 3, 4, 5}, out), "");
}

TEST(PolygonTriangulator, TrianglesAreWoundLikeThePolygon) {
  // Clockwise in the xy plane: the normal is -z, and so is every triangle's.
  const std::vector<glm::dvec3> v = {{0, 0, 0}, {0, 2, 0}, {1, 1, 0}, {2, 2, 0}, {2, 0, 0}};
  PolygonTriangulator t;
  std::vector<glm::uvec3> out;
  ImportSummary s;
  t.triangulate(v, std::vector<unsigned>{0, 1, 2, 3, 4}, out, s);
  ASSERT_EQ(out.size(), 3u);
  for (const glm::uvec3 tri : out)
    EXPECT_LT(glm::cross(v[tri.y] - v[tri.x], v[tri.z] - v[tri.x]).z, 0.0);
}

TEST(PolygonTriangulator, HugeConvexPolygonIsFannedWithoutClipping) {
  std::vector<glm::dvec3> v;
  std::vector<unsigned> corners;
  const unsigned n = PolygonTriangulator::kMaxClippedCorners + 10;
  for (unsigned k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * k / n;
    v.emplace_back(std::cos(a), std::sin(a), 0.0);
    corners.push_back(k);
  }
  PolygonTriangulator t;
  std::vector<glm::uvec3> out;
  ImportSummary s;
  t.triangulate(v, corners, out, s);
  EXPECT_EQ(s.fallbacks, 0u);
  ASSERT_EQ(out.size(), n - 2);
  EXPECT_EQ(out.back(), glm::uvec3(0, n - 2, n - 1));
}

}  // namespace
}  // namespace phongdiff::scene
