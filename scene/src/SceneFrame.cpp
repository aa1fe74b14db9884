#include "phongdiff/scene/SceneFrame.hpp"

namespace phongdiff::scene {

glm::dvec3 frameOrigin(const Scene& world, Coordinates coordinates) {
  switch (coordinates) {
    case Coordinates::CameraRelative:
      return world.camera.eye;
    case Coordinates::LookAtRelative:
      return world.camera.lookat;
    case Coordinates::World:
    default:
      return glm::dvec3(0.0);
  }
}

Scene moveOrigin(const Scene& world, glm::dvec3 origin) {
  Scene s = world;
  for (Object& o : s.objects)
    for (glm::dvec3& p : o.mesh.positions) p -= origin;
  for (Light& l : s.lights) l.position -= origin;
  s.camera.eye -= origin;
  s.camera.lookat -= origin;
  return s;
}

}  // namespace phongdiff::scene
