#include <gtest/gtest.h>

#include <cmath>

#include "phongdiff/scene/VertexNormals.hpp"

namespace phongdiff::scene {
namespace {

void expectVec(glm::dvec3 a, glm::dvec3 b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(VertexNormals, FlatQuadHasThePlaneNormalEverywhere) {
  Mesh m;
  m.positions = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  computeVertexNormals(m);
  ASSERT_EQ(m.normals.size(), 4u);
  for (const glm::dvec3& n : m.normals) expectVec(n, {0, 0, 1});
}

TEST(VertexNormals, CubeCornerWithOneTrianglePerFaceIsTheDiagonal) {
  // The corner of a tetrahedron cut from the positive octant: three faces of equal
  // area meet at the origin, their outward normals are -X, -Y, -Z.
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 3, 2}, {0, 1, 3}, {0, 2, 1}, {1, 2, 3}};
  computeVertexNormals(m);
  expectVec(m.normals[0], -glm::dvec3(1.0) / std::sqrt(3.0));
}

TEST(VertexNormals, AreaWeightingWorkedOutByHand) {
  // Vertex (1,0,0) of the same tetrahedron: faces -Y and -Z have cross products of
  // length 1, the slanted face (1,1,1) of length sqrt(3) (area sqrt(3)/2). Their
  // sum is (0,-1,0) + (0,0,-1) + (1,1,1) = (1,0,0); an unweighted average of unit
  // normals would not be axis-aligned.
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 3, 2}, {0, 1, 3}, {0, 2, 1}, {1, 2, 3}};
  computeVertexNormals(m);
  expectVec(m.normals[1], {1, 0, 0});
  expectVec(m.normals[2], {0, 1, 0});
  expectVec(m.normals[3], {0, 0, 1});
}

TEST(VertexNormals, UnequalAreasWeighTheSum) {
  // A triangle of area 2 in z = 0 (cross (0,0,4)) and one of area 1/2 in y = 0
  // (cross (0,-1,0)) share vertex 0: normal = (0,-1,4) / sqrt(17).
  Mesh m;
  m.positions = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {1, 0, 0}, {0, 0, 1}};
  m.triangles = {{0, 1, 2}, {0, 3, 4}};
  computeVertexNormals(m);
  expectVec(m.normals[0], glm::dvec3(0, -1, 4) / std::sqrt(17.0));
}

TEST(VertexNormals, CancellingFacesFallBackToTheLargestFace) {
  // At vertex 0: +Z with length 2, and two -Z faces of length 1: the sum is zero.
  Mesh m;
  m.positions = {{0, 0, 0}, {2, 0, 0}, {0, 1, 0}, {0, 1, 0}, {1, 0, 0}, {0, -1, 0}, {-1, 0, 0}};
  m.triangles = {{0, 1, 2}, {0, 3, 4}, {0, 5, 6}};
  ASSERT_EQ(faceNormal(m, 0) + faceNormal(m, 1) + faceNormal(m, 2), glm::dvec3(0.0));
  computeVertexNormals(m);
  expectVec(m.normals[0], {0, 0, 1});
}

TEST(VertexNormals, ExactlyOppositeTwinsGiveAUnitNormalNotNaN) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 1}};
  computeVertexNormals(m);
  for (const glm::dvec3& n : m.normals) {
    EXPECT_NEAR(glm::length(n), 1.0, 1e-12);
    EXPECT_NEAR(std::abs(n.z), 1.0, 1e-12);
  }
}

TEST(VertexNormals, VertexWithoutAreaGetsZero) {
  // Vertex 3 is unused; vertices 4..6 only carry a zero-area triangle.
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}, {0, 0, 2}, {1, 0, 2}, {2, 0, 2}};
  m.triangles = {{0, 1, 2}, {4, 5, 6}};
  computeVertexNormals(m);
  expectVec(m.normals[3], {0, 0, 0});
  for (int v = 4; v < 7; ++v) expectVec(m.normals[v], {0, 0, 0});
  expectVec(m.normals[0], {0, 0, 1});
}

}  // namespace
}  // namespace phongdiff::scene
