#include "phongdiff/scene/Transform.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace phongdiff::scene {

glm::dmat4 Transform::matrix() const {
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), translate);
  m = glm::rotate(m, glm::radians(rotateDeg.z), glm::dvec3(0, 0, 1));
  m = glm::rotate(m, glm::radians(rotateDeg.y), glm::dvec3(0, 1, 0));
  m = glm::rotate(m, glm::radians(rotateDeg.x), glm::dvec3(1, 0, 0));
  return glm::scale(m, scale);
}

void applyTransform(Mesh& mesh, const Transform& transform) {
  const glm::dmat4 m = transform.matrix();
  for (glm::dvec3& p : mesh.positions) p = glm::dvec3(m * glm::dvec4(p, 1.0));
}

}  // namespace phongdiff::scene
