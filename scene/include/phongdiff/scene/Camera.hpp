#pragma once
// The seed's pinhole camera (docs/scene.md, "Camera"), computed once by the loader and used by
// every renderer: the same view and projection matrices, the same near/far.
#include <glm/glm.hpp>

namespace phongdiff::scene {

struct Camera {
  glm::dvec3 eye{0.0, 0.0, 1.0};
  glm::dvec3 lookat{0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  // Frustum bounds on the near plane, as for glm::frustum / glFrustum.
  double left = -1.0, right = 1.0, bottom = -1.0, top = 1.0;
  double near = 0.1, far = 100.0;
  // True for the fovy form: its aspect follows the image, so a new image size
  // changes left/right (setImageSize). The seed camera keeps its sensor.
  bool aspectFromImage = false;

  glm::dmat4 view() const;        // lookAt(eye, lookat, up), right-handed
  glm::dmat4 projection() const;  // frustum(left, right, bottom, top, near, far)
};

// Sensor W x H (mm) at focal length f: frustum(-W/2 n/f, W/2 n/f, -H/2 n/f, H/2 n/f, n, far).
Camera seedCamera(glm::dvec3 eye, glm::dvec3 lookat, glm::dvec3 up, double focal, glm::dvec2 sensor,
                  double near, double far);

// Symmetric frustum from a vertical field of view; aspect = width / height.
Camera fovyCamera(glm::dvec3 eye, glm::dvec3 lookat, glm::dvec3 up, double fovyDeg, double aspect,
                  double near, double far);

struct NearFar {
  double near;
  double far;
};

// near/far fitted to a bounding sphere (centre, radius) seen from eye along the
// view direction; the rule is documented in docs/scene.md.
NearFar fitNearFar(glm::dvec3 eye, glm::dvec3 lookat, glm::dvec3 centre, double radius);

}  // namespace phongdiff::scene
