#include "phongdiff/scene/Primitives.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace phongdiff::scene {

namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

bool positive(double x) {
  return std::isfinite(x) && x > 0.0;
}

}  // namespace

Mesh uvSphere(int rings, int segments, double radius) {
  require(rings >= 2 && segments >= 3 && positive(radius),
          "uv_sphere: expected rings >= 2, segments >= 3, radius > 0");
  Mesh m;
  const double pi = std::numbers::pi;
  m.positions.emplace_back(0.0, radius, 0.0);  // north pole, index 0
  for (int r = 1; r < rings; ++r) {
    const double theta = pi * r / rings;  // from +Y
    for (int s = 0; s < segments; ++s) {
      const double phi = 2.0 * pi * s / segments;
      // phi grows from +Z towards +X, so that (north, ring r, next) is CCW from outside.
      m.positions.emplace_back(radius * std::sin(theta) * std::sin(phi), radius * std::cos(theta),
                               radius * std::sin(theta) * std::cos(phi));
    }
  }
  const unsigned south = static_cast<unsigned>(m.positions.size());
  m.positions.emplace_back(0.0, -radius, 0.0);
  const auto ring = [&](int r, int s) {
    return static_cast<unsigned>(1 + (r - 1) * segments + (s % segments));
  };
  for (int s = 0; s < segments; ++s) m.triangles.emplace_back(0u, ring(1, s), ring(1, s + 1));
  for (int r = 1; r + 1 < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const unsigned a = ring(r, s), b = ring(r + 1, s), c = ring(r + 1, s + 1), d = ring(r, s + 1);
      m.triangles.emplace_back(a, b, c);
      m.triangles.emplace_back(a, c, d);
    }
  }
  for (int s = 0; s < segments; ++s)
    m.triangles.emplace_back(south, ring(rings - 1, s + 1), ring(rings - 1, s));
  return m;
}

Mesh icosphere(int subdivisions, double radius) {
  require(subdivisions >= 0 && subdivisions <= 8 && positive(radius),
          "icosphere: expected 0 <= subdivisions <= 8, radius > 0");
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  Mesh m;
  m.positions = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                 {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& p : m.positions) p = glm::normalize(p);
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<unsigned, unsigned>, unsigned> midpoint;  // edge -> new vertex, shared
    const auto mid = [&](unsigned a, unsigned b) {
      const std::pair<unsigned, unsigned> key(std::min(a, b), std::max(a, b));
      const auto [it, inserted] = midpoint.try_emplace(key, 0u);
      if (inserted) {
        it->second = static_cast<unsigned>(m.positions.size());
        m.positions.push_back(glm::normalize(m.positions[a] + m.positions[b]));
      }
      return it->second;
    };
    std::vector<glm::uvec3> next;
    next.reserve(m.triangles.size() * 4);
    for (const glm::uvec3 f : m.triangles) {
      const unsigned ab = mid(f.x, f.y), bc = mid(f.y, f.z), ca = mid(f.z, f.x);
      next.emplace_back(f.x, ab, ca);
      next.emplace_back(f.y, bc, ab);
      next.emplace_back(f.z, ca, bc);
      next.emplace_back(ab, bc, ca);
    }
    m.triangles = std::move(next);
  }
  for (auto& p : m.positions) p *= radius;
  return m;
}

Mesh torus(double majorRadius, double minorRadius, int rings, int segments) {
  require(rings >= 3 && segments >= 3 && positive(minorRadius) && positive(majorRadius) &&
              minorRadius < majorRadius,
          "torus: expected rings >= 3, segments >= 3, 0 < minor_radius < major_radius");
  Mesh m;
  const double pi = std::numbers::pi;
  for (int r = 0; r < rings; ++r) {
    const double u = 2.0 * pi * r / rings;  // around Y, from +Z towards +X
    const glm::dvec3 out(std::sin(u), 0.0, std::cos(u));
    for (int s = 0; s < segments; ++s) {
      const double v = 2.0 * pi * s / segments;  // around the tube, from outside towards +Y
      m.positions.push_back(out * (majorRadius + minorRadius * std::cos(v)) +
                            glm::dvec3(0.0, minorRadius * std::sin(v), 0.0));
    }
  }
  const auto at = [&](int r, int s) {
    return static_cast<unsigned>((r % rings) * segments + (s % segments));
  };
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const unsigned a = at(r, s), b = at(r + 1, s), c = at(r + 1, s + 1), d = at(r, s + 1);
      m.triangles.emplace_back(a, b, c);
      m.triangles.emplace_back(a, c, d);
    }
  }
  return m;
}

Mesh plane(double size, int subdivisions) {
  require(positive(size) && subdivisions >= 1, "plane: expected size > 0, subdivisions >= 1");
  Mesh m;
  const int n = subdivisions;
  for (int i = 0; i <= n; ++i) {    // along Z
    for (int j = 0; j <= n; ++j) {  // along X
      m.positions.emplace_back(size * (static_cast<double>(j) / n - 0.5), 0.0,
                               size * (static_cast<double>(i) / n - 0.5));
    }
  }
  const auto at = [&](int i, int j) { return static_cast<unsigned>(i * (n + 1) + j); };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      // Seen from +Y, +Z then +X is counter-clockwise: (x,z) -> (x,z+1) -> (x+1,z+1).
      m.triangles.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
  return m;
}

Mesh cube(double size) {
  require(positive(size), "cube: expected size > 0");
  Mesh m;
  const double h = size * 0.5;
  // Each face: outward axis n and two in-plane axes u, v with cross(u, v) = n.
  const std::array<std::array<glm::dvec3, 3>, 6> faces = {{
      {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}},
      {{{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}}},
      {{{0, 1, 0}, {0, 0, 1}, {1, 0, 0}}},
      {{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}},
      {{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}},
      {{{0, 0, -1}, {0, 1, 0}, {1, 0, 0}}},
  }};
  for (const auto& [n, u, v] : faces) {
    const unsigned base = static_cast<unsigned>(m.positions.size());
    m.positions.push_back(h * (n - u - v));
    m.positions.push_back(h * (n + u - v));
    m.positions.push_back(h * (n + u + v));
    m.positions.push_back(h * (n - u + v));
    m.triangles.emplace_back(base, base + 1, base + 2);
    m.triangles.emplace_back(base, base + 2, base + 3);
  }
  return m;
}

}  // namespace phongdiff::scene
