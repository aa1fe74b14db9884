#pragma once
// Pipeline<T>'s walk from a draw order entry to its set-up pieces, shared by the frame
// (Pipeline.cpp) and explain (PipelineTrace.cpp), which must see the very same pieces.
#include <array>

#include "Clipper.hpp"
#include "Pipeline.hpp"
#include "TriangleSetup.hpp"

namespace phongdiff::software {

template <typename T>
template <typename F>
void Pipeline<T>::forEachPiece(std::uint32_t draw, F&& f) const {
  const scene::TriangleRef ref = refOf(draw);
  const ObjectData& o = objects_[ref.object];
  const glm::uvec3 idx = o.triangles[ref.triangle];
  const std::uint32_t c0 = outcodeOf(o, idx.x), c1 = outcodeOf(o, idx.y), c2 = outcodeOf(o, idx.z);
  if ((c0 | c1 | c2) & kNotFinite) return;  // no defined position: draw nothing
  // Entirely outside one frustum plane: nothing of it can be seen (draw's clip_tri).
  if (c0 & c1 & c2) return;
  const bool gouraud = options_.shading == scene::Shading::Gouraud;
  if ((c0 | c1 | c2) == 0) {
    std::array<SetupVertex, 3> v;
    for (int k = 0; k < 3; ++k) {
      const unsigned i = idx[k];
      v[k].screen = o.screen[i];
      v[k].attr = o.varyings(i, gouraud);
    }
    f(v, false);
    return;
  }
  std::array<ClipVertex<T>, kMaxClipVertices> poly;
  for (int k = 0; k < 3; ++k) {
    const unsigned v = idx[k];
    ClipVertex<T>& cv = poly[k];
    const ClipPositions p = clipPositions(o, v);
    cv.clip = p.clip;
    cv.clipT = p.clipT;
    cv.rounding = ViewportRounding::VertexStage;
    // The clipper carries every slot: an unused one as 0.
    const std::array<const V3*, 3> attr = o.varyings(v, gouraud);
    for (std::size_t a = 0; a < attr.size(); ++a) cv.attr[a] = attr[a] ? *attr[a] : V3(T(0));
  }
  const bool screenLinear = options_.interpolation == scene::Interpolation::Affine;
  const int n = clipPolygon(poly, 3, c0 | c1 | c2, screenLinear);
  // draw's emit_poly with the last vertex provoking: (p[i-1], p[i], p[0]).
  for (int i = 2; i < n; ++i)
    f(std::array<SetupVertex, 3>{setupVertex(poly[i - 1]), setupVertex(poly[i]),
                                 setupVertex(poly[0])},
      true);
}

// The window positions of a piece's three setup vertices.
std::array<WindowVertex, 3> windowOf(const auto& v) {
  return {v[0].screen.window, v[1].screen.window, v[2].screen.window};
}

template <typename T>
template <typename Dest, typename F>
void Pipeline<T>::forEachSetUp(std::uint32_t draw, Dest&& dest, F&& f) const {
  std::uint32_t fan = 0;
  forEachPiece(draw, [&](const std::array<SetupVertex, 3>& v, bool) {
    std::array<int, 3> order;
    // Set up in place: a copy from the stack would read in 16 bytes what setup wrote
    // in 4, which stalls store-to-load forwarding on every field.
    if (setupTriangle(windowOf(v), width_, height_, dest(), order))
      f(pieceId(draw, fan, order[0] == 1));
    ++fan;
  });
}

}  // namespace phongdiff::software
