#pragma once
// Clipping of one triangle in clip space exactly as Mesa's draw module does it for
// llvmpipe (draw_pipe_clip.c): Sutherland-Hodgman against the six frustum planes
// (no guard band for triangles; measured, see docs/rasterization.md), in draw's plane
// order, each crossing interpolated from the vertex nearer to the plane.
#include <array>
#include <cstdint>

#include <glm/glm.hpp>

#include "TriangleSetup.hpp"
#include "phongdiff/scene/PhongModel.hpp"

namespace phongdiff::software {

template <typename T>
struct ClipVertex {
  glm::vec4 clip;                       // float clip position: coverage and depth
  glm::vec<4, T, glm::defaultp> clipT;  // the same in T: 1/w and t for the varyings
  std::array<scene::Vec3<T>, 3> attr;   // the varyings (meaning set by the shading mode)
  // A vertex of the triangle keeps the vertex stage's window position; one the clipper
  // makes gets the clipper's (draw_pipe_clip.c's rounding).
  ViewportRounding rounding = ViewportRounding::Clipper;
};

// Each plane can add one vertex: 3 + 6.
inline constexpr int kMaxClipVertices = 9;

// Mesa draw's plane numbering (draw_context.c): bit k set = outside plane k.
enum ClipPlane : std::uint32_t {
  kClipRight = 1u << 0,   // x <= w
  kClipLeft = 1u << 1,    // x >= -w
  kClipTop = 1u << 2,     // y <= w
  kClipBottom = 1u << 3,  // y >= -w
  kClipNear = 1u << 4,    // z >= -w
  kClipFar = 1u << 5,     // z <= w
};

// Planes the clip position is outside of (NaN counts as outside every plane).
std::uint32_t outcode(const glm::vec4& clip);

// Clips poly[0..n) against the planes in `planes`, lowest bit first, and returns the
// new vertex count (0 when nothing is left or a distance is not finite). Varyings use
// the clip-space t (perspective) or, when screenLinear, draw's screen-space t (GLSL
// noperspective).
template <typename T>
int clipPolygon(std::array<ClipVertex<T>, kMaxClipVertices>& poly, int n, std::uint32_t planes,
                bool screenLinear);

}  // namespace phongdiff::software
