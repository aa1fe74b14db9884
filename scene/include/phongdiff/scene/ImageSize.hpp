#pragma once
#include <string>

#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::scene {

// A new pixel grid for the same view (--size). The seed camera keeps its sensor,
// so the frustum is unchanged; a fovy camera keeps its vertical field of view
// and takes the new aspect. Throws InputError for sizes outside 1..16384.
void setImageSize(Scene& scene, int width, int height);

}  // namespace phongdiff::scene
