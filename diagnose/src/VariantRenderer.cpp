#include "phongdiff/diagnose/VariantRenderer.hpp"

#include <optional>
#include <stdexcept>
#include <utility>

#include "phongdiff/scene/VertexNormals.hpp"
#include "phongdiff/software/SoftwareRenderer.hpp"

namespace phongdiff::diagnose {

scene::Scene withFlippedNormals(const scene::Scene& scene) {
  scene::Scene s = scene;
  for (scene::Object& o : s.objects) {
    if (o.mesh.normals.size() != o.mesh.positions.size()) scene::computeVertexNormals(o.mesh);
    for (glm::dvec3& n : o.mesh.normals) n = -n;
    for (glm::uvec3& t : o.mesh.triangles) std::swap(t.y, t.z);
  }
  return s;
}

VariantRenderer::VariantRenderer(const scene::Scene& scene, const scene::RenderOptions& correct)
    : scene_(scene), correct_(correct) {}

core::Image VariantRenderer::render(const Variant& variant) {
  const std::string key = variant.renderKey();
  auto it = cache_.find(key);
  if (it == cache_.end()) {
    software::SoftwareRenderer renderer;
    std::optional<scene::Scene> flipped;  // must outlive the frame (scene::Renderer)
    if (variant.flipsNormals()) flipped = withFlippedNormals(scene_);
    renderer.prepare(flipped ? *flipped : scene_, variant.renderOptions(correct_));
    it = cache_.emplace(key, renderer.render()).first;
  }
  core::Image image = it->second;
  variant.applyImageMistakes(image);
  return image;
}

}  // namespace phongdiff::diagnose
