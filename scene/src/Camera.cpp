#include "phongdiff/scene/Camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace phongdiff::scene {

glm::dmat4 Camera::view() const {
  return glm::lookAtRH(eye, lookat, up);
}

glm::dmat4 Camera::projection() const {
  return glm::frustumRH_NO(left, right, bottom, top, near, far);
}

Camera seedCamera(glm::dvec3 eye, glm::dvec3 lookat, glm::dvec3 up, double focal, glm::dvec2 sensor,
                  double near, double far) {
  Camera c;
  c.eye = eye;
  c.lookat = lookat;
  c.up = up;
  const double s = near / focal;
  c.left = -0.5 * sensor.x * s;
  c.right = 0.5 * sensor.x * s;
  c.bottom = -0.5 * sensor.y * s;
  c.top = 0.5 * sensor.y * s;
  c.near = near;
  c.far = far;
  return c;
}

Camera fovyCamera(glm::dvec3 eye, glm::dvec3 lookat, glm::dvec3 up, double fovyDeg, double aspect,
                  double near, double far) {
  Camera c;
  c.eye = eye;
  c.lookat = lookat;
  c.up = up;
  const double h = near * std::tan(glm::radians(fovyDeg) * 0.5);
  c.top = h;
  c.bottom = -h;
  c.right = h * aspect;
  c.left = -h * aspect;
  c.near = near;
  c.far = far;
  c.aspectFromImage = true;
  return c;
}

NearFar fitNearFar(glm::dvec3 eye, glm::dvec3 lookat, glm::dvec3 centre, double radius) {
  // Depth of the sphere along the view axis, widened by 1% so that no vertex sits on a plane.
  const glm::dvec3 dir = glm::normalize(lookat - eye);
  const double d = glm::dot(centre - eye, dir);
  const double r = std::max(radius, 1e-300) * 1.01;
  const double far = std::max(d + r, r);
  // Eye inside or behind the near side of the sphere: keep far/near at 1e4 so that
  // float depth keeps its precision; what lies nearer is clipped.
  const double near = std::max(d - r, far * 1e-4);
  return {near, far};
}

}  // namespace phongdiff::scene
