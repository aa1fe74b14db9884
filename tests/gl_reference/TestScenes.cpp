#include "TestScenes.hpp"

#include "phongdiff/scene/VertexNormals.hpp"

namespace phongdiff::gl_reference::test {

scene::Scene emptyScene(int width, int height) {
  scene::Scene s;
  s.name = "test";
  s.sourcePath = "test.json";
  s.image.width = width;
  s.image.height = height;
  s.image.background = glm::dvec3(0.25, 0.5, 0.75);
  s.ambient = glm::dvec3(0.2);
  s.camera = scene::fovyCamera(glm::dvec3(0, 0, 5), glm::dvec3(0), glm::dvec3(0, 1, 0), 60.0,
                               double(width) / height, 0.1, 100.0);
  return s;
}

void addObject(scene::Scene& s, const std::vector<glm::dvec3>& corners, glm::dvec3 color,
               const scene::Material& material) {
  scene::Object o;
  o.name = "object" + std::to_string(s.objects.size());
  o.material = material;
  for (std::size_t i = 0; i + 2 < corners.size(); i += 3) {
    const auto base = static_cast<unsigned>(o.mesh.positions.size());
    for (std::size_t k = 0; k < 3; ++k) {
      o.mesh.positions.push_back(corners[i + k]);
      o.mesh.colors.push_back(color);
    }
    o.mesh.triangles.emplace_back(base, base + 1, base + 2);
  }
  scene::computeVertexNormals(o.mesh);
  s.objects.push_back(std::move(o));
}

glm::ivec2 pixelOf(const scene::Scene& s, glm::dvec3 p) {
  const glm::dvec4 clip = s.camera.projection() * s.camera.view() * glm::dvec4(p, 1.0);
  const double xw = (clip.x / clip.w * 0.5 + 0.5) * s.image.width;
  const double yw = (clip.y / clip.w * 0.5 + 0.5) * s.image.height;
  return {static_cast<int>(xw), s.image.height - 1 - static_cast<int>(yw)};
}

glm::dvec3 pointUnderPixel(const scene::Scene& s, glm::ivec2 px, glm::dvec3 a, glm::dvec3 n) {
  const double xw = px.x + 0.5;
  const double yw = (s.image.height - 1 - px.y) + 0.5;
  const glm::dvec4 ndc(xw / s.image.width * 2.0 - 1.0, yw / s.image.height * 2.0 - 1.0, 0.0, 1.0);
  const glm::dmat4 inv = glm::inverse(s.camera.projection() * s.camera.view());
  glm::dvec4 q = inv * ndc;
  const glm::dvec3 dir = glm::dvec3(q) / q.w - s.camera.eye;
  const double t = glm::dot(a - s.camera.eye, n) / glm::dot(dir, n);
  return s.camera.eye + t * dir;
}

const float* rgbaAt(const core::Image& image, glm::ivec2 px) {
  return image.pixel(px.x, px.y);
}

int triangleAt(const core::Image& image, glm::ivec2 px) {
  return image.primitive[static_cast<std::size_t>(px.y) * image.width + px.x];
}

}  // namespace phongdiff::gl_reference::test
