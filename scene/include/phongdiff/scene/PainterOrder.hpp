#pragma once
// The seed's painter's algorithm: every triangle of the scene (numbered over all
// objects in scene order, as in Image::primitive) sorted by mean camera-space
// depth, far to near. Computed here once so that every renderer draws the same order.
#include <cstdint>
#include <vector>

#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::scene {

struct TriangleRef {
  std::uint32_t object;    // index into Scene::objects
  std::uint32_t triangle;  // index into that object's mesh.triangles
};

std::vector<TriangleRef> painterOrder(const Scene& scene);

}  // namespace phongdiff::scene
