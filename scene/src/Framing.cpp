#include "phongdiff/scene/Framing.hpp"

#include <array>
#include <cmath>
#include <sstream>

#include "phongdiff/core/InputError.hpp"

namespace phongdiff::scene {

namespace {

struct ViewEntry {
  const char* name;
  View view;
  glm::dvec3 direction;  // from the centre to the eye
  glm::dvec3 up;
};

// Auto last: its direction is iso's until autoView has chosen.
const std::array<ViewEntry, 8> kViews = {{
    {"front", View::Front, {0, 0, 1}, {0, 1, 0}},
    {"back", View::Back, {0, 0, -1}, {0, 1, 0}},
    {"left", View::Left, {-1, 0, 0}, {0, 1, 0}},
    {"right", View::Right, {1, 0, 0}, {0, 1, 0}},
    {"top", View::Top, {0, 1, 0}, {0, 0, -1}},
    {"bottom", View::Bottom, {0, -1, 0}, {0, 0, 1}},
    {"iso", View::Iso, {1, 1, 1}, {0, 1, 0}},
    {"auto", View::Auto, {1, 1, 1}, {0, 1, 0}},
}};

const ViewEntry& entry(View view) {
  for (const ViewEntry& e : kViews)
    if (e.view == view) return e;
  return kViews.back();
}

std::string fmt(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace

std::optional<View> viewNamed(std::string_view name) {
  for (const ViewEntry& e : kViews)
    if (name == e.name) return e.view;
  return std::nullopt;
}

const char* viewName(View view) {
  return entry(view).name;
}

Framing frameSphere(const BoundingSphere& bounds, View view, double aspect,
                    const std::string& file) {
  const glm::dvec3 c = bounds.centre;
  if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z) ||
      !std::isfinite(bounds.radius))
    throw core::InputError(file, "", "expected a model of finite extent to frame");
  if (!(bounds.radius > 0.0))
    throw core::InputError(file, "",
                           "expected a model with some extent to frame, every vertex is at (" +
                               fmt(c.x) + ", " + fmt(c.y) + ", " + fmt(c.z) +
                               "): no camera can frame it");
  const ViewEntry& e = entry(view);
  // The sphere's outline, seen from distance d, spans r / sqrt(d^2 - r^2) in tangent
  // units; it is to span kFramingFill of the shorter side's half tangent t.
  const double halfTan = std::tan(0.5 * kFramingFovyDeg * 3.14159265358979323846 / 180.0);
  const double t = kFramingFill * std::min(halfTan, halfTan * aspect);
  const double d = bounds.radius * std::sqrt(1.0 + 1.0 / (t * t));
  return {c + d * glm::normalize(e.direction), c, e.up};
}

double viewedAreaShare(const Scene& scene, View view) {
  const glm::dvec3 d = glm::normalize(entry(view).direction);
  double seen = 0.0, total = 0.0;
  for (const Object& o : scene.objects)
    for (const glm::uvec3& t : o.mesh.triangles) {
      const glm::dvec3 a = o.mesh.positions[t.x];
      // Twice the area along the unit normal: |cross| and |cross . d| carry the same factor.
      const glm::dvec3 n = glm::cross(o.mesh.positions[t.y] - a, o.mesh.positions[t.z] - a);
      const double area = glm::length(n);
      if (!std::isfinite(area)) continue;
      total += area;
      seen += std::abs(glm::dot(n, d));
    }
  return total > 0.0 ? seen / total : 0.0;
}

View autoView(const Scene& scene) {
  double most = viewedAreaShare(scene, View::Iso);
  if (most >= kEdgeOnShare) return View::Iso;
  View best = View::Iso;
  for (const View v : {View::Front, View::Back, View::Left, View::Right, View::Top, View::Bottom}) {
    const double share = viewedAreaShare(scene, v);
    if (share > most) {
      most = share;
      best = v;
    }
  }
  return best;
}

std::vector<Light> defaultLights(const BoundingSphere& bounds, const Framing& framing) {
  const glm::dvec3 back = framing.eye - framing.lookat;
  const double d = glm::length(back);
  const glm::dvec3 b = back / d;
  const glm::dvec3 right = glm::normalize(glm::cross(framing.up, b));
  const glm::dvec3 up = glm::cross(b, right);
  const auto at = [&](double x, double y, double z) {
    return bounds.centre + d * glm::normalize(x * right + y * up + z * b);
  };
  return {
      {at(-0.6, 0.8, 1.0), glm::dvec3(0.75), std::nullopt},  // key
      {at(1.0, -0.2, 0.6), glm::dvec3(0.35), std::nullopt},  // fill
      {at(0.3, 0.9, -1.0), glm::dvec3(0.3), std::nullopt},   // rim
  };
}

Material defaultMaterial() {
  Material m;
  m.ka = glm::dvec3(0.3);
  m.kd = glm::dvec3(0.7);
  m.ks = glm::dvec3(0.4);
  m.n = 32.0;
  return m;
}

}  // namespace phongdiff::scene
