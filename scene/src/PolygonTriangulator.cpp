#include "phongdiff/scene/PolygonTriangulator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace phongdiff::scene {

namespace {

double cross2(glm::dvec2 a, glm::dvec2 b) {
  return a.x * b.y - a.y * b.x;
}

// One proper crossing: the segments cross at a point inside both. Touching (a corner on the
// other segment) and overlapping collinear segments do not count: a polygon that touches
// itself (a hole bridged to its outline) is still simple enough to clip.
// Orientations within `eps` of zero count as zero (on the line).
bool properlyCross(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d, double eps) {
  const double o1 = cross2(b - a, c - a), o2 = cross2(b - a, d - a);
  const double o3 = cross2(d - c, a - c), o4 = cross2(d - c, b - c);
  return ((o1 > eps && o2 < -eps) || (o1 < -eps && o2 > eps)) &&
         ((o3 > eps && o4 < -eps) || (o3 < -eps && o4 > eps));
}

}  // namespace

void PolygonTriangulator::triangulate(std::span<const glm::dvec3> positions,
                                      std::span<const unsigned> corners,
                                      std::vector<glm::uvec3>& out, ImportSummary& summary) {
  // A corner repeated at once ("f 1 2 2 3", or the last corner again) adds nothing.
  ring_.clear();
  for (const unsigned c : corners)
    if (ring_.empty() || ring_.back() != c) ring_.push_back(c);
  while (ring_.size() > 1 && ring_.front() == ring_.back()) ring_.pop_back();
  const std::size_t n = ring_.size();
  if (n < 3) {
    ++summary.degenerate;
    return;
  }
  const glm::dvec3 p0 = positions[ring_[0]];
  if (n == 3) {
    if (glm::cross(positions[ring_[1]] - p0, positions[ring_[2]] - p0) == glm::dvec3(0.0)) {
      ++summary.degenerate;
      return;
    }
    out.emplace_back(ring_[0], ring_[1], ring_[2]);
    return;
  }
  // Newell's normal, twice the vector area, about the first corner; and the area of the
  // fan, which is zero only when every corner lies on one line.
  glm::dvec3 normal(0.0);
  double fanArea = 0.0;
  glm::dvec3 lo = p0, hi = p0;
  for (std::size_t k = 1; k < n; ++k) {
    const glm::dvec3 p = positions[ring_[k]];
    const glm::dvec3 c = glm::cross(p - p0, positions[ring_[(k + 1) % n]] - p0);
    normal += c;
    fanArea += glm::length(c);
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  if (fanArea == 0.0) {
    ++summary.degenerate;
    return;
  }
  ++summary.polygons;
  next_.resize(n);
  prev_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    next_[k] = static_cast<std::uint32_t>((k + 1) % n);
    prev_[k] = static_cast<std::uint32_t>((k + n - 1) % n);
  }
  remaining_ = n;
  if (normal == glm::dvec3(0.0)) {  // lobes whose areas cancel: a figure eight
    ++summary.fallbacks;
    fan(0, out);
    return;
  }
  normal = glm::normalize(normal);
  double below = 0.0, above = 0.0;
  for (std::size_t k = 1; k < n; ++k) {
    const double d = glm::dot(positions[ring_[k]] - p0, normal);
    below = std::min(below, d);
    above = std::max(above, d);
  }
  if (above - below > kPlanarTolerance * glm::length(hi - lo)) ++summary.nonPlanar;
  planarCoordinates(positions, normal);
  if (n > kMaxClippedCorners) {
    if (!convex()) ++summary.fallbacks;
    fan(0, out);
    return;
  }
  if (selfIntersecting()) {
    ++summary.fallbacks;
    fan(0, out);
    return;
  }
  if (clipEars(out) == Cut::Done) return;
  // No ear left: what remains has no area (collinear corners), or the polygon is not
  // simple in a way the crossing test does not see (a corner on another edge). The rest
  // is fanned around its first remaining corner.
  std::size_t first = cursor_;
  double area = 0.0;
  std::size_t k = cursor_;
  do {
    first = std::min(first, k);
    area += cross2(plane_[k], plane_[next_[k]]);
    k = next_[k];
  } while (k != cursor_);
  if (area > 0.0) {
    ++summary.fallbacks;
    fan(first, out);
  }
}

void PolygonTriangulator::planarCoordinates(std::span<const glm::dvec3> positions,
                                            glm::dvec3 normal) {
  // u, v, normal right-handed: the polygon winds counter-clockwise in (u, v).
  const glm::dvec3 axis =
      std::abs(normal.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0);
  const glm::dvec3 u = glm::normalize(glm::cross(axis, normal));
  const glm::dvec3 v = glm::cross(normal, u);
  const glm::dvec3 p0 = positions[ring_[0]];
  plane_.resize(ring_.size());
  glm::dvec2 lo(0.0), hi(0.0);
  for (std::size_t k = 0; k < ring_.size(); ++k) {
    const glm::dvec3 d = positions[ring_[k]] - p0;
    plane_[k] = glm::dvec2(glm::dot(d, u), glm::dot(d, v));
    lo = glm::min(lo, plane_[k]);
    hi = glm::max(hi, plane_[k]);
  }
  // Rounding in the projection moves a corner that lies on an edge in the file a little
  // off it: orientations this small (relative to the polygon's size squared) are taken
  // as zero.
  const double size = glm::length(hi - lo);
  eps_ = kCollinearTolerance * size * size;
}

bool PolygonTriangulator::selfIntersecting() const {
  const std::size_t n = plane_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec2 a = plane_[i], b = plane_[(i + 1) % n];
    const glm::dvec2 lo = glm::min(a, b), hi = glm::max(a, b);
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours share a corner
      const glm::dvec2 c = plane_[j], d = plane_[(j + 1) % n];
      if (std::max(c.x, d.x) < lo.x || std::min(c.x, d.x) > hi.x || std::max(c.y, d.y) < lo.y ||
          std::min(c.y, d.y) > hi.y)
        continue;
      if (properlyCross(a, b, c, d, eps_)) return true;
    }
  }
  return false;
}

bool PolygonTriangulator::convex() const {
  // Every corner turns left, and all of them together once around (a pentagram turns left
  // at every corner too, twice around).
  const std::size_t n = plane_.size();
  double turning = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const glm::dvec2 in = plane_[k] - plane_[(k + n - 1) % n];
    const glm::dvec2 out = plane_[(k + 1) % n] - plane_[k];
    const double turn = cross2(in, out);
    if (!(turn > 0.0)) return false;
    turning += std::atan2(turn, glm::dot(in, out));
  }
  return turning < 3.0 * std::numbers::pi;
}

double PolygonTriangulator::orient(std::size_t a, std::size_t b, std::size_t c) const {
  return cross2(plane_[b] - plane_[a], plane_[c] - plane_[a]);
}

PolygonTriangulator::Cut PolygonTriangulator::clipEars(std::vector<glm::uvec3>& out) {
  const std::uint64_t n = ring_.size();
  budget_ = 8 * n * n + 64;
  std::size_t i = 1, misses = 0;
  while (remaining_ > 3) {
    cursor_ = i;
    if (budget_ == 0) return Cut::Stuck;
    if (isEar(i)) {
      const std::size_t p = prev_[i], nx = next_[i];
      out.emplace_back(ring_[p], ring_[i], ring_[nx]);
      next_[p] = static_cast<std::uint32_t>(nx);
      prev_[nx] = static_cast<std::uint32_t>(p);
      --remaining_;
      i = nx;
      misses = 0;
      continue;
    }
    i = next_[i];
    if (++misses >= remaining_) return Cut::Stuck;
  }
  if (orient(prev_[i], i, next_[i]) > 0.0)
    out.emplace_back(ring_[prev_[i]], ring_[i], ring_[next_[i]]);
  remaining_ = 0;
  return Cut::Done;
}

bool PolygonTriangulator::isEar(std::size_t i) {
  const std::size_t p = prev_[i], nx = next_[i];
  if (!(orient(p, i, nx) > 0.0)) return false;  // reflex or flat: not an ear
  const glm::dvec2 a = plane_[p], b = plane_[i], c = plane_[nx];
  const glm::dvec2 lo = glm::min(a, glm::min(b, c)), hi = glm::max(a, glm::max(b, c));
  // The corners of the ear in counter-clockwise order, each with the two after it: the
  // wedge of the ear at that corner runs from the first to the second.
  const std::size_t corner[3] = {p, i, nx};
  for (std::size_t j = next_[nx]; j != p; j = next_[j]) {
    if (budget_ > 0) --budget_;
    const glm::dvec2 q = plane_[j];
    if (q.x < lo.x || q.x > hi.x || q.y < lo.y || q.y > hi.y) continue;
    int at = -1;
    for (int k = 0; k < 3; ++k)
      if (q == plane_[corner[k]]) at = k;
    if (at < 0) {
      // Inside or on the ear: cutting it would cover that corner's surroundings twice.
      if (orient(p, i, j) >= -eps_ && orient(i, nx, j) >= -eps_ && orient(nx, p, j) >= -eps_)
        return false;
      continue;
    }
    // The outline passes through a corner of the ear again (a bridged hole): the ear is
    // still one if neither edge at that second pass runs into it.
    const glm::dvec2 k0 = plane_[corner[at]];
    const glm::dvec2 from = plane_[corner[(at + 1) % 3]] - k0;
    const glm::dvec2 to = plane_[corner[(at + 2) % 3]] - k0;
    for (const std::size_t w : {prev_[j], next_[j]}) {
      const glm::dvec2 d = plane_[w] - k0;
      if (cross2(from, d) > 0.0 && cross2(d, to) > 0.0) return false;
    }
  }
  return true;
}

void PolygonTriangulator::fan(std::size_t first, std::vector<glm::uvec3>& out) const {
  for (std::size_t k = next_[first]; next_[k] != first; k = next_[k])
    out.emplace_back(ring_[first], ring_[k], ring_[next_[k]]);
}

}  // namespace phongdiff::scene
