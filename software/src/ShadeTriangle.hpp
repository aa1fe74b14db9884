#pragma once
// What the shading pass needs of one set-up triangle: llvmpipe-style interpolation
// planes for 1/w and the varyings (lp_state_setup.c), in the shading arithmetic T.
#include <array>
#include <cstdint>

#include "PlaneSetup.hpp"
#include "phongdiff/scene/PhongModel.hpp"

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

// Varying slots: gouraud uses kColour only (the lit colour), phong all three. The colour
// comes first, so that gouraud's planes are the first floats after the origin (its pass
// reads two 32-byte blocks of a triangle, not three).
inline constexpr int kColour = 0;
inline constexpr int kPosition = 1;
inline constexpr int kNormal = 2;
// How many slots, from slot 0, a shading's planes fill.
inline constexpr int kGouraudVaryings = kColour + 1;
inline constexpr int kPhongVaryings = 3;

// Where pixel (px, py) is on triangle s: the plane arguments and, when perspective-correct,
// w = 1 / (1/w interpolated).
template <typename T>
struct PlanePoint {
  T u, v, w;
};

template <bool Perspective, typename T>
PlanePoint<T> planePoint(const ShadeTriangle<T>& s, int px, int py) {
  // Exact for llvmpipe's planes (origin 0): no per-pixel choice between the two kinds.
  const T u = static_cast<T>(px) - s.originX, v = static_cast<T>(py) - s.originY;
  T w = T(1);
  if constexpr (Perspective) w = T(1) / s.oow.at(u, v);
  return {u, v, w};
}

// Varying `slot` at that point, as the shading pass and `phongdiff explain` both use it.
template <bool Perspective, typename T>
scene::Vec3<T> varyingAt(const ShadeTriangle<T>& s, const PlanePoint<T>& q, int slot) {
  const scene::Vec3<T> v(s.attr[slot][0].at(q.u, q.v), s.attr[slot][1].at(q.u, q.v),
                         s.attr[slot][2].at(q.u, q.v));
  if constexpr (Perspective) return v * q.w;
  return v;
}

}  // namespace phongdiff::software
