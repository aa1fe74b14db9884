#include "SceneFrame.hpp"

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

Scene movedShell(const Scene& world, glm::dvec3 origin) {
  Scene s;
  s.name = world.name;
  s.sourcePath = world.sourcePath;
  for (const Object& o : world.objects) s.objects.push_back({o.name, {}, o.material});
  s.camera = world.camera;
  s.image = world.image;
  s.ambient = world.ambient;
  s.lights = world.lights;
  for (Light& l : s.lights) l.position -= origin;
  s.camera.eye -= origin;
  s.camera.lookat -= origin;
  return s;
}

}  // namespace phongdiff::scene
