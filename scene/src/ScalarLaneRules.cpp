#include "phongdiff/scene/ScalarLaneRules.hpp"

#include "phongdiff/scene/PhongModel.hpp"

namespace phongdiff::scene {

float powForLane(float x, float n) {
  return Lane<float>::pow(x, n);
}

glm::vec3 safeNormalizeForLane(glm::vec3 v) {
  return safeNormalize(v);
}

}  // namespace phongdiff::scene
