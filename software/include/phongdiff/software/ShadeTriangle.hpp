#pragma once
// What the shading pass needs of one set-up triangle: llvmpipe-style interpolation
// planes for 1/w and the varyings (lp_state_setup.c), in the shading arithmetic T.
#include <array>
#include <cstdint>

#include "phongdiff/scene/PhongModel.hpp"
#include "phongdiff/software/PlaneSetup.hpp"

namespace phongdiff::software {

template <typename T>
struct ShadeTriangle {
  Plane<T> oow;        // 1/w; perspective mode only
  T originX, originY;  // every plane is evaluated at (px - originX, py - originY)
  // [varying][component], of the varying times 1/w when perspective-correct.
  std::array<std::array<Plane<T>, 3>, 3> attr;
  scene::Vec3<T> flat;     // the one colour of flat shading
  std::int32_t object;     // index into the scene's objects
  std::int32_t primitive;  // scene-wide triangle id
};

// Varying slots: gouraud uses kColour only (the lit colour), phong all three.
inline constexpr int kPosition = 0;
inline constexpr int kNormal = 1;
inline constexpr int kColour = 2;

}  // namespace phongdiff::software
