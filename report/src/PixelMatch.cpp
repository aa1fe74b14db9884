#include "phongdiff/report/PixelMatch.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace phongdiff::report {

namespace {

// What a removal takes out of one point's sum.
using Removed = std::function<glm::dvec3(const scene::ShadingTerms&)>;

struct Candidate {
  std::string without;
  Removed removed;
};

std::vector<Candidate> candidates(const scene::ShadingTerms& t) {
  std::vector<Candidate> out;
  out.push_back({"ambient", [](const scene::ShadingTerms& s) { return s.ambient; }});
  const auto sum = [](bool diffuse) {
    return [diffuse](const scene::ShadingTerms& s) {
      glm::dvec3 total(0.0);
      for (const scene::LightTerms& l : s.lights) total += diffuse ? l.diffuse : l.specular;
      return total;
    };
  };
  out.push_back({"diffuse", sum(true)});
  out.push_back({"specular", sum(false)});
  if (t.lights.size() > 1) {
    for (std::size_t i = 0; i < t.lights.size(); ++i) {
      const int light = t.lights[i].light;
      const auto one = [light](bool diffuse) {
        return [light, diffuse](const scene::ShadingTerms& s) {
          for (const scene::LightTerms& l : s.lights)
            if (l.light == light) return diffuse ? l.diffuse : l.specular;
          return glm::dvec3(0.0);
        };
      };
      out.push_back({"light " + std::to_string(light) + " diffuse", one(true)});
      out.push_back({"light " + std::to_string(light) + " specular", one(false)});
    }
  }
  return out;
}

glm::dvec3 clamped(const glm::dvec3& v) {
  return glm::clamp(v, glm::dvec3(0.0), glm::dvec3(1.0));
}

// The renderer's colour with `removed` taken out of the sum (before the clamp).
glm::dvec3 without(const scene::RendererExplanation& e, const Removed& removed) {
  if (e.terms) return clamped(e.terms->unclamped - removed(*e.terms));
  glm::dvec3 mix(0.0);
  for (std::size_t k = 0; k < e.vertexTerms.size() && k < 3; ++k)
    mix += e.barycentrics[static_cast<int>(k)] *
           clamped(e.vertexTerms[k].unclamped - removed(e.vertexTerms[k]));
  return mix;
}

double distance(const std::array<float, 4>& user, const glm::dvec3& v) {
  double d = 0.0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(double(user[c]) - v[c]));
  return d;
}

}  // namespace

PixelMatch matchUserPixel(const UserPixel& user,
                          const std::vector<scene::RendererExplanation>& renderers) {
  PixelMatch m;
  m.user = user;
  m.tolerance = user.eightBit ? 1.0 / 255.0 : 0.0;
  for (const scene::RendererExplanation& e : renderers) {
    const glm::dvec3 value(e.value[0], e.value[1], e.value[2]);
    const double d = distance(user.value, value);
    m.distances.push_back(d);
    // Coverage must agree too: a user's background is not a shaded pixel of that colour.
    const bool sameCoverage = (user.value[3] > 0.5f) == e.covered || user.eightBit;
    if (d <= m.tolerance && sameCoverage) m.equalTo.push_back(e.renderer);
  }
  if (!m.equalTo.empty()) return m;
  for (const scene::RendererExplanation& e : renderers) {
    if (!e.covered) continue;
    const scene::ShadingTerms* sample =
        e.terms ? &*e.terms : (e.vertexTerms.empty() ? nullptr : &e.vertexTerms.front());
    if (!sample) continue;
    for (const Candidate& c : candidates(*sample)) {
      const glm::dvec3 v = without(e, c.removed);
      const double d = distance(user.value, v);
      // A removal that changes nothing explains nothing.
      if (distance(e.value, v) == 0.0) continue;
      if (!m.closest || d < m.closest->distance)
        m.closest = TermRemoval{e.renderer, c.without, v, d};
    }
  }
  return m;
}

}  // namespace phongdiff::report
