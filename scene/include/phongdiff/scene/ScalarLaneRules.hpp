#pragma once
// The one-lane rules that the vector lanes (Float8.hpp) apply to single lanes in the rare
// cases (an exponent that is not a small integer; a vector too long or too short to
// normalise directly), compiled for the baseline CPU in scene/src/ScalarLaneRules.cpp.
#include <glm/glm.hpp>

namespace phongdiff::scene {

float powForLane(float x, float n);
glm::vec3 safeNormalizeForLane(glm::vec3 v);

}  // namespace phongdiff::scene
