#pragma once
// Renders a variant of one scene with the software renderer: its render options, its scene
// (normals flipped) and its image mistakes. Variants that share a render (renderKey) are
// rendered once.
#include <map>
#include <string>

#include "phongdiff/core/Image.hpp"
#include "phongdiff/diagnose/Variant.hpp"
#include "phongdiff/scene/RenderOptions.hpp"
#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::diagnose {

class VariantRenderer {
 public:
  // `correct`: what the scene should look like (the command line's render options).
  VariantRenderer(const scene::Scene& scene, const scene::RenderOptions& correct);

  // The variant's image as an 8-bit writer would leave it (values in [0, 1]), with
  // coverage and triangle ids moved with the pixels.
  core::Image render(const Variant& variant);
  int renders() const { return static_cast<int>(cache_.size()); }

 private:
  const scene::Scene& scene_;
  scene::RenderOptions correct_;
  std::map<std::string, core::Image> cache_;  // by Variant::renderKey
};

// The scene with every vertex normal negated (computed first where absent) and every
// triangle's winding reversed, so that the face normals flat shading takes flip too.
scene::Scene withFlippedNormals(const scene::Scene& scene);

}  // namespace phongdiff::diagnose
