#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <tuple>

#include "MeshTopology.hpp"
#include "phongdiff/scene/Primitives.hpp"
#include "phongdiff/scene/VertexNormals.hpp"

namespace phongdiff::scene {
namespace {

glm::dvec3 centroid(const Mesh& m, std::size_t t) {
  const glm::uvec3 f = m.triangles[t];
  return (m.positions[f.x] + m.positions[f.y] + m.positions[f.z]) / 3.0;
}

// Every face and every vertex normal points away from the centre (sphere-like meshes).
void expectOutwardFromOrigin(Mesh m) {
  computeVertexNormals(m);
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    EXPECT_GT(glm::dot(faceNormal(m, t), centroid(m, t)), 0.0) << "triangle " << t;
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    EXPECT_GT(glm::dot(m.normals[v], m.positions[v]), 0.0) << "vertex " << v;
    EXPECT_NEAR(glm::length(m.normals[v]), 1.0, 1e-12);
  }
}

TEST(Primitives, UvSphereCountsClosedOutwardAndOnTheRadius) {
  const Mesh m = uvSphere(8, 12, 2.5);
  EXPECT_EQ(m.positions.size(), 2u + 7u * 12u);
  EXPECT_EQ(m.triangles.size(), 2u * 12u * 7u);
  EXPECT_TRUE(test::isClosedAndConsistent(m));
  for (const glm::dvec3& p : m.positions) EXPECT_NEAR(glm::length(p), 2.5, 1e-12);
  expectOutwardFromOrigin(m);
}

TEST(Primitives, UvSphereSmallestHasTwoBands) {
  const Mesh m = uvSphere(2, 3, 1.0);
  EXPECT_EQ(m.positions.size(), 5u);
  EXPECT_EQ(m.triangles.size(), 6u);
  EXPECT_TRUE(test::isClosedAndConsistent(m));
  expectOutwardFromOrigin(m);
}

TEST(Primitives, IcosphereCountsClosedOutward) {
  for (int s = 0; s <= 3; ++s) {
    const Mesh m = icosphere(s, 0.75);
    const unsigned p = 1u << (2 * s);  // 4^s
    EXPECT_EQ(m.positions.size(), 10u * p + 2u);
    EXPECT_EQ(m.triangles.size(), 20u * p);
    EXPECT_TRUE(test::isClosedAndConsistent(m)) << "subdivisions " << s;
    for (const glm::dvec3& v : m.positions) EXPECT_NEAR(glm::length(v), 0.75, 1e-12);
    expectOutwardFromOrigin(m);
  }
}

TEST(Primitives, TorusCountsClosedAndNormalsPointAwayFromTheTubeCentre) {
  const double major = 2.0, minor = 0.5;
  Mesh m = torus(major, minor, 24, 12);
  EXPECT_EQ(m.positions.size(), 24u * 12u);
  EXPECT_EQ(m.triangles.size(), 2u * 24u * 12u);
  EXPECT_TRUE(test::isClosedAndConsistent(m));
  computeVertexNormals(m);
  const auto tubeCentre = [&](glm::dvec3 p) {
    return glm::normalize(glm::dvec3(p.x, 0.0, p.z)) * major;
  };
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const glm::dvec3 out = m.positions[v] - tubeCentre(m.positions[v]);
    EXPECT_NEAR(glm::length(out), minor, 1e-12);
    EXPECT_GT(glm::dot(m.normals[v], out), 0.0) << "vertex " << v;
  }
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const glm::dvec3 c = centroid(m, t);
    EXPECT_GT(glm::dot(faceNormal(m, t), c - tubeCentre(c)), 0.0) << "triangle " << t;
  }
}

TEST(Primitives, PlaneFacesUpWithBoundaryEdgesUsedOnce) {
  Mesh m = plane(4.0, 3);
  EXPECT_EQ(m.positions.size(), 16u);
  EXPECT_EQ(m.triangles.size(), 18u);
  computeVertexNormals(m);
  for (const glm::dvec3& n : m.normals) EXPECT_NEAR(glm::length(n - glm::dvec3(0, 1, 0)), 0, 1e-12);
  int boundary = 0, interior = 0;
  for (const auto& [edge, count] : test::edgeUse(m)) {
    EXPECT_TRUE(count == 1 || count == 2);
    (count == 1 ? boundary : interior) += 1;
  }
  EXPECT_EQ(boundary, 4 * 3);
  for (const glm::dvec3& p : m.positions) {
    EXPECT_LE(std::abs(p.x), 2.0);
    EXPECT_LE(std::abs(p.z), 2.0);
    EXPECT_EQ(p.y, 0.0);
  }
}

TEST(Primitives, CubeHasFlatOutwardFacesAndIsClosedByPosition) {
  Mesh m = cube(2.0);
  EXPECT_EQ(m.positions.size(), 24u);
  EXPECT_EQ(m.triangles.size(), 12u);
  computeVertexNormals(m);
  for (std::size_t v = 0; v < 24; ++v) {
    const glm::dvec3 n = m.normals[v];
    // Axis-aligned unit normal on the side of the face the vertex lies on.
    EXPECT_NEAR(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(n, m.positions[v]), 1.0, 1e-12);  // half the size
  }
  for (const glm::dvec3& p : m.positions)
    EXPECT_EQ(glm::dvec3(std::abs(p.x), std::abs(p.y), std::abs(p.z)), glm::dvec3(1.0));
  // Weld the 24 vertices into the 8 corners: then every edge is used twice, once each way.
  std::map<std::tuple<double, double, double>, unsigned> corner;
  Mesh welded;
  for (const glm::dvec3& p : m.positions)
    corner.try_emplace({p.x, p.y, p.z}, static_cast<unsigned>(corner.size()));
  for (const glm::uvec3& t : m.triangles) {
    glm::uvec3 w;
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 p = m.positions[t[k]];
      w[k] = corner.at({p.x, p.y, p.z});
    }
    welded.triangles.push_back(w);
  }
  EXPECT_EQ(corner.size(), 8u);
  EXPECT_TRUE(test::isClosedAndConsistent(welded));
}

TEST(Primitives, BadParametersThrow) {
  EXPECT_THROW(uvSphere(1, 8, 1.0), std::invalid_argument);
  EXPECT_THROW(uvSphere(4, 2, 1.0), std::invalid_argument);
  EXPECT_THROW(uvSphere(4, 8, 0.0), std::invalid_argument);
  EXPECT_THROW(icosphere(9, 1.0), std::invalid_argument);
  EXPECT_THROW(icosphere(-1, 1.0), std::invalid_argument);
  EXPECT_THROW(torus(1.0, 1.0, 8, 8), std::invalid_argument);
  EXPECT_THROW(torus(1.0, 0.2, 2, 8), std::invalid_argument);
  EXPECT_THROW(plane(1.0, 0), std::invalid_argument);
  EXPECT_THROW(cube(-1.0), std::invalid_argument);
  EXPECT_THROW(cube(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace phongdiff::scene
