#pragma once
// What every renderer makes of a scene before its first frame, by one set of rules
// (docs/scene.md): the frame of reference and the camera and lights moved into it,
// the view-projection matrix, each object's first triangle id and Phong terms, the painter's
// order, and the meshes checked. No mesh is copied: a renderer moves each vertex as it
// reads it, p - origin in double (scene::movedShell).
#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "phongdiff/scene/PainterOrder.hpp"
#include "phongdiff/scene/PhongModel.hpp"
#include "phongdiff/scene/RenderOptions.hpp"
#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::scene {

struct PreparedFrame {
  glm::dvec3 origin{0.0};  // frameOrigin(world, options.coordinates)
  Scene shell;             // movedShell(world, origin): camera, lights, materials, no meshes
  glm::dmat4 mvp{1.0};     // projection * view of the moved camera, in double
  // Per object: the scene-wide id of its triangle 0 (Image::primitive counts over all
  // objects in scene order); the total fits int32.
  std::vector<std::int32_t> firstPrimitive;
  std::size_t triangleCount = 0;
  std::vector<TriangleRef> painterOrder;  // Visibility::Painter only; else empty
  Terms terms;
  ModelRules model;

  // Object o's terms in T: what can contribute, decided once (makePhongTerms).
  template <typename T>
  PhongTerms<T> termsOf(std::size_t o) const {
    return makePhongTerms<T>(shell.objects[o].material, shell, terms, model);
  }
};

// Throws InputError (file, /objects/i/mesh, what was expected) where a triangle's index is
// outside its vertex list, where normals or colours are neither absent nor one per vertex,
// or where the scene has more than 2^31 - 1 triangles.
PreparedFrame prepareFrame(const Scene& world, const RenderOptions& options);

}  // namespace phongdiff::scene
