#include "phongdiff/software/SceneFrame.hpp"

namespace phongdiff::software {

glm::dvec3 frameOrigin(const scene::Scene& world, scene::Coordinates coordinates) {
  switch (coordinates) {
    case scene::Coordinates::CameraRelative:
      return world.camera.eye;
    case scene::Coordinates::LookAtRelative:
      return world.camera.lookat;
    case scene::Coordinates::World:
    default:
      return glm::dvec3(0.0);
  }
}

scene::Scene moveOrigin(const scene::Scene& world, glm::dvec3 origin) {
  scene::Scene s = world;
  for (scene::Object& o : s.objects)
    for (glm::dvec3& p : o.mesh.positions) p -= origin;
  for (scene::Light& l : s.lights) l.position -= origin;
  s.camera.eye -= origin;
  s.camera.lookat -= origin;
  return s;
}

}  // namespace phongdiff::software
