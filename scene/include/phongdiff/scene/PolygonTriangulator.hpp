#pragma once
// The faces of a mesh file as triangles (docs/scene.md, "Polygons"): every reader of a
// file format with polygons hands each face to triangulate(). A polygon is cut into
// triangles in its best-fit plane (Newell's normal) by ear clipping, in a stable order: the
// corners are visited in the face's order from its second one, each ear is cut off as
// (previous, ear, next) and the visit goes on at the corner after it, so that a convex
// polygon gives the fan (0 1 2), (0 2 3), ... Faces of zero area or with fewer than three
// distinct corners are dropped; a polygon that is not simple in its plane is fanned around
// its first corner. Each case is counted in the ImportSummary.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "phongdiff/scene/ImportSummary.hpp"

namespace phongdiff::scene {

class PolygonTriangulator {
 public:
  // Polygons of more corners than this are not ear-clipped: a convex one is fanned (the
  // same triangles), any other counts as a fallback and is fanned too. The bound keeps a
  // file's cost near linear in its size (ear clipping is quadratic in the corners).
  static constexpr std::size_t kMaxClippedCorners = 1024;
  // A polygon whose corners lie farther than this fraction of its size from its best-fit
  // plane counts as non-planar (it is still triangulated in that plane).
  static constexpr double kPlanarTolerance = 1e-3;
  // Twice a triangle's area below this fraction of the polygon's size squared is taken as
  // zero when testing whether a corner lies inside an ear or two edges cross.
  static constexpr double kCollinearTolerance = 1e-12;

  // Appends the triangles of one face to `out`: `corners` index `positions` in the face's
  // order (indices were checked by the reader). Counts the face in `summary`.
  void triangulate(std::span<const glm::dvec3> positions, std::span<const unsigned> corners,
                   std::vector<glm::uvec3>& out, ImportSummary& summary);

 private:
  enum class Cut { Done, Stuck };

  void planarCoordinates(std::span<const glm::dvec3> positions, glm::dvec3 normal);
  bool selfIntersecting() const;
  bool convex() const;
  Cut clipEars(std::vector<glm::uvec3>& out);
  bool isEar(std::size_t i);
  double orient(std::size_t a, std::size_t b, std::size_t c) const;
  void fan(std::size_t first, std::vector<glm::uvec3>& out) const;

  // Scratch, kept between faces: the cleaned ring, its plane coordinates, and the
  // remaining ring as a linked list over positions in `ring_`.
  std::vector<unsigned> ring_;
  std::vector<glm::dvec2> plane_;
  std::vector<std::uint32_t> next_, prev_;
  std::size_t remaining_ = 0;
  double eps_ = 0.0;          // kCollinearTolerance times the polygon's size squared
  std::size_t cursor_ = 0;    // a corner still in the ring
  std::uint64_t budget_ = 0;  // point tests ear clipping may still spend on this face
};

}  // namespace phongdiff::scene
