#pragma once
// Scenes built in code for the renderer tests (no loader needed), and the pixels of their
// images. Two cameras: makeScene looks down -z from the origin, so that the plane z = -1
// fills the image; emptyScene looks at the origin from (0, 0, 5), with pixelOf and
// pointUnderPixel to find where a world point lands.
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "phongdiff/core/Image.hpp"
#include "phongdiff/scene/Camera.hpp"
#include "phongdiff/scene/Scene.hpp"
#include "phongdiff/scene/VertexNormals.hpp"

namespace phongdiff::test {

// A width x height scene named "test" with background (0.25, 0.5, 0.75), the given
// ambient and a camera from `eye` to `lookat` (+Y up, near 0.1, far 100); no lights, no
// objects.
inline scene::Scene testScene(int width, int height, glm::dvec3 ambient, glm::dvec3 eye,
                              glm::dvec3 lookat, double fovyDeg) {
  scene::Scene s;
  s.name = "test";
  s.sourcePath = "test.json";
  s.image.width = width;
  s.image.height = height;
  s.image.background = glm::dvec3(0.25, 0.5, 0.75);
  s.ambient = ambient;
  s.camera = scene::fovyCamera(eye, lookat, {0, 1, 0}, fovyDeg, static_cast<double>(width) / height,
                               0.1, 100.0);
  return s;
}

// Eye at the origin looking down -z with a 90 degree field of view: the plane z = -1
// maps x, y in [-1, 1] onto the whole image, so window = ((x + 1) W / 2, (y + 1) H / 2).
// Ambient 1.
inline scene::Scene makeScene(int width, int height) {
  return testScene(width, height, glm::dvec3(1.0), {0, 0, 0}, {0, 0, -1}, 90.0);
}

// Eye at (0, 0, 5) looking at the origin, fovy 60 degrees; ambient (0.2, 0.2, 0.2).
inline scene::Scene emptyScene(int width, int height) {
  return testScene(width, height, glm::dvec3(0.2), {0, 0, 5}, {0, 0, 0}, 60.0);
}

// A material that shows the vertex colour unchanged: ka * Ia = 1, no diffuse, no specular.
inline scene::Material unlit() {
  scene::Material m;
  m.ka = glm::dvec3(1.0);
  m.kd = glm::dvec3(0.0);
  m.ks = glm::dvec3(0.0);
  return m;
}

// Appends an indexed mesh as an object, normals from scene::computeVertexNormals.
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

// Appends an object of separate triangles (corners a, b, c of each in turn), every vertex
// of one colour.
inline void addTriangles(scene::Scene& s, const std::vector<glm::dvec3>& corners, glm::dvec3 colour,
                         const scene::Material& material = {}) {
  std::vector<glm::uvec3> triangles;
  const std::size_t whole = corners.size() / 3 * 3;
  for (unsigned i = 0; i < whole; i += 3) triangles.emplace_back(i, i + 1, i + 2);
  addObject(s, {corners.begin(), corners.begin() + static_cast<std::ptrdiff_t>(whole)},
            std::move(triangles), std::vector<glm::dvec3>(whole, colour), material);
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

// Image pixel (column, row with row 0 at the top) whose centre is nearest to the
// projection of world point p.
inline glm::ivec2 pixelOf(const scene::Scene& s, glm::dvec3 p) {
  const glm::dvec4 clip = s.camera.projection() * s.camera.view() * glm::dvec4(p, 1.0);
  const double xw = (clip.x / clip.w * 0.5 + 0.5) * s.image.width;
  const double yw = (clip.y / clip.w * 0.5 + 0.5) * s.image.height;
  return {static_cast<int>(xw), s.image.height - 1 - static_cast<int>(yw)};
}

// The world point on the plane through a with normal n seen through the centre of
// image pixel px (double precision ray cast).
inline glm::dvec3 pointUnderPixel(const scene::Scene& s, glm::ivec2 px, glm::dvec3 a,
                                  glm::dvec3 n) {
  const double xw = px.x + 0.5;
  const double yw = (s.image.height - 1 - px.y) + 0.5;
  const glm::dvec4 ndc(xw / s.image.width * 2.0 - 1.0, yw / s.image.height * 2.0 - 1.0, 0.0, 1.0);
  const glm::dmat4 inv = glm::inverse(s.camera.projection() * s.camera.view());
  const glm::dvec4 q = inv * ndc;
  const glm::dvec3 dir = glm::dvec3(q) / q.w - s.camera.eye;
  const double t = glm::dot(a - s.camera.eye, n) / glm::dot(dir, n);
  return s.camera.eye + t * dir;
}

// The RGBA of a pixel, row 0 at the top.
inline const float* at(const core::Image& im, int x, int y) {
  return im.pixel(x, y);
}
inline const float* at(const core::Image& im, glm::ivec2 px) {
  return im.pixel(px.x, px.y);
}

// The visible triangle's index at a pixel (the renderer must have written the ids).
inline int triangleAt(const core::Image& im, glm::ivec2 px) {
  return im.primitive[static_cast<std::size_t>(px.y) * im.width + px.x];
}

// Pixels with alpha above one half.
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

}  // namespace phongdiff::test
