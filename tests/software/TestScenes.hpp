#pragma once
// Scenes built in code for the software renderer tests (no loader needed).
#include <cmath>
#include <vector>

#include "phongdiff/core/Image.hpp"
#include "phongdiff/scene/Camera.hpp"
#include "phongdiff/scene/Scene.hpp"
#include "phongdiff/scene/VertexNormals.hpp"
#include "phongdiff/software/SoftwareRenderer.hpp"

namespace phongdiff::software::test {

// Eye at the origin looking down -z with a 90 degree field of view: the plane z = -1
// maps x, y in [-1, 1] onto the whole image, so window = ((x + 1) W / 2, (y + 1) H / 2).
inline scene::Scene makeScene(int width, int height) {
  scene::Scene s;
  s.name = "test";
  s.sourcePath = "test.json";
  s.image.width = width;
  s.image.height = height;
  s.image.background = glm::dvec3(0.25, 0.5, 0.75);
  s.camera = scene::fovyCamera({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 90.0,
                               static_cast<double>(width) / height, 0.1, 100.0);
  s.ambient = glm::dvec3(1.0);
  return s;
}

// A material that shows the vertex colour unchanged: ka * Ia = 1, no diffuse, no specular.
inline scene::Material unlit() {
  scene::Material m;
  m.ka = glm::dvec3(1.0);
  m.kd = glm::dvec3(0.0);
  m.ks = glm::dvec3(0.0);
  return m;
}

inline void addObject(scene::Scene& s, std::vector<glm::dvec3> positions,
                      std::vector<glm::uvec3> triangles, std::vector<glm::dvec3> colours = {},
                      scene::Material material = unlit()) {
  scene::Object o;
  o.name = "object" + std::to_string(s.objects.size());
  o.mesh.positions = std::move(positions);
  o.mesh.triangles = std::move(triangles);
  o.mesh.colors = std::move(colours);
  o.material = material;
  scene::computeVertexNormals(o.mesh);
  s.objects.push_back(std::move(o));
}

// A UV sphere of rings x segments quads (2 triangles each, minus the pole caps).
inline void addSphere(scene::Scene& s, glm::dvec3 centre, double radius, int rings, int segments,
                      scene::Material material) {
  std::vector<glm::dvec3> p, c;
  std::vector<glm::uvec3> t;
  const double pi = std::acos(-1.0);
  for (int r = 0; r <= rings; ++r) {
    const double theta = pi * r / rings;
    for (int g = 0; g <= segments; ++g) {
      const double phi = 2.0 * pi * g / segments;
      const glm::dvec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                         std::sin(theta) * std::sin(phi));
      p.push_back(centre + radius * n);
      c.push_back(0.5 * (n + 1.0));
    }
  }
  const unsigned row = static_cast<unsigned>(segments) + 1;
  for (unsigned r = 0; r < static_cast<unsigned>(rings); ++r)
    for (unsigned g = 0; g < static_cast<unsigned>(segments); ++g) {
      const unsigned a = r * row + g, b = a + 1, d = a + row, e = d + 1;
      if (r != 0) t.push_back({a, d, b});
      if (r + 1 != static_cast<unsigned>(rings)) t.push_back({b, d, e});
    }
  addObject(s, p, t, c, material);
}

inline core::Image renderScene(const scene::Scene& s, scene::RenderOptions o = {},
                               Precision p = Precision::Float) {
  SoftwareRenderer r(p);
  r.prepare(s, o);
  return r.render();
}

inline const float* at(const core::Image& im, int x, int y) {
  return im.pixel(x, y);
}

inline int covered(const core::Image& im) {
  int n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) n += im.pixel(x, y)[3] > 0.5f ? 1 : 0;
  return n;
}

inline bool anyNaN(const core::Image& im) {
  for (float v : im.rgba)
    if (std::isnan(v)) return true;
  return false;
}

}  // namespace phongdiff::software::test
