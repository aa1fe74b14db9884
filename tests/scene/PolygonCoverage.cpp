#include "PolygonCoverage.hpp"

#include <algorithm>
#include <cmath>

namespace phongdiff::scene::test {

namespace {

double cross2(glm::dvec2 a, glm::dvec2 b) {
  return a.x * b.y - a.y * b.x;
}

double orient(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  return cross2(b - a, c - a);
}

// Separated when one triangle's edge has the whole other triangle on its outer side (or
// on the line): both are counter-clockwise, so the inside of an edge is on its left.
bool separatedBy(const glm::dvec2 t[3], const glm::dvec2 u[3]) {
  for (int e = 0; e < 3; ++e) {
    const glm::dvec2 a = t[e], b = t[(e + 1) % 3];
    if (orient(a, b, u[0]) <= 0 && orient(a, b, u[1]) <= 0 && orient(a, b, u[2]) <= 0) return true;
  }
  return false;
}

bool properlyCross(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d);
  const double o3 = orient(c, d, a), o4 = orient(c, d, b);
  return ((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0));
}

// Even-odd rule: the edges of a bridge are crossed twice and cancel.
bool inside(const std::vector<glm::dvec2>& outline, glm::dvec2 p) {
  bool in = false;
  for (std::size_t i = 0, j = outline.size() - 1; i < outline.size(); j = i++) {
    const glm::dvec2 a = outline[i], b = outline[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

}  // namespace

double twiceSignedArea(const std::vector<glm::dvec2>& outline) {
  double a = 0.0;
  for (std::size_t i = 0; i < outline.size(); ++i)
    a += cross2(outline[i], outline[(i + 1) % outline.size()]);
  return a;
}

std::string coverageProblem(const std::vector<glm::dvec2>& vertices,
                            const std::vector<unsigned>& outlineIndices,
                            const std::vector<glm::uvec3>& triangles, double relTol) {
  std::vector<glm::dvec2> outline;
  for (const unsigned i : outlineIndices) outline.push_back(vertices[i]);
  const double polygon = twiceSignedArea(outline);
  double sum = 0.0;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const glm::dvec2 a = vertices[triangles[t].x], b = vertices[triangles[t].y],
                     c = vertices[triangles[t].z];
    const double area = orient(a, b, c);
    if (!(area > 0.0)) return "triangle " + std::to_string(t) + " is not counter-clockwise";
    sum += area;
    if (!inside(outline, (a + b + c) / 3.0))
      return "triangle " + std::to_string(t) + " has its centroid outside the polygon";
    for (std::size_t e = 0; e < outline.size(); ++e)
      for (int k = 0; k < 3; ++k) {
        const glm::dvec2 p = vertices[triangles[t][k]], q = vertices[triangles[t][(k + 1) % 3]];
        if (properlyCross(p, q, outline[e], outline[(e + 1) % outline.size()]))
          return "triangle " + std::to_string(t) + " crosses edge " + std::to_string(e);
      }
  }
  if (std::abs(sum - polygon) > relTol * std::abs(polygon))
    return "areas add up to " + std::to_string(sum / 2) + ", the polygon's is " +
           std::to_string(polygon / 2);
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (std::size_t u = t + 1; u < triangles.size(); ++u) {
      const glm::dvec2 a[3] = {vertices[triangles[t].x], vertices[triangles[t].y],
                               vertices[triangles[t].z]};
      const glm::dvec2 b[3] = {vertices[triangles[u].x], vertices[triangles[u].y],
                               vertices[triangles[u].z]};
      if (!separatedBy(a, b) && !separatedBy(b, a))
        return "triangle " + std::to_string(t) + " overlaps triangle " + std::to_string(u);
    }
  return "";
}

}  // namespace phongdiff::scene::test
