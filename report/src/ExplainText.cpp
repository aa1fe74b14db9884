#include <algorithm>
#include <cmath>
#include <cstdio>

#include "phongdiff/core/TextFormat.hpp"
#include "phongdiff/report/ExplainReport.hpp"
#include "phongdiff/report/Provenance.hpp"
#include "phongdiff/scene/RenderOptionWords.hpp"

namespace phongdiff::report {

namespace {

using core::formatText;

// One RGB row of the terms table: three aligned columns.
std::string rgb(const glm::dvec3& v) {
  return formatText("%11.7f %11.7f %11.7f", v.r, v.g, v.b);
}

std::string vecText(const glm::dvec3& v) {
  return formatText("(%.7g, %.7g, %.7g)", v.x, v.y, v.z);
}

int eightBit(double v) {
  return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

std::string valueText(const std::array<float, 4>& v) {
  return formatText("%.9g %.9g %.9g  alpha %g  (8-bit %d %d %d)", v[0], v[1], v[2], v[3],
                    eightBit(v[0]), eightBit(v[1]), eightBit(v[2]));
}

// `text` after `first`, wrapped at 90 columns with continuation lines indented to match.
std::string wrapped(const std::string& first, const std::string& text) {
  constexpr std::size_t kWidth = 90;
  const std::string indent(first.size(), ' ');
  std::string out = first, line;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    if (!line.empty() && first.size() + line.size() + 1 + word.size() > kWidth) {
      out += line + "\n" + indent;
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    start = end + 1;
  }
  return out + line + "\n";
}

const char* title(const std::string& renderer) {
  if (renderer == "software") return "software (float)";
  if (renderer == "oracle") return "oracle (double)";
  return "gl (GLSL)";
}

void termsText(const scene::ShadingTerms& t, const std::string& indent, std::string& out) {
  out += indent + formatText("%-26s%s\n", "ambient", rgb(t.ambient).c_str());
  for (const scene::LightTerms& l : t.lights) {
    out += indent + formatText("light %d  L %s  N.L %.7g  R.V %.7g  attenuation %.7g\n", l.light,
                               vecText(l.L).c_str(), l.nDotL, l.rDotV, l.attenuation);
    out += indent + formatText("  %-24s%s\n", "diffuse", rgb(l.diffuse).c_str());
    out += indent + formatText("  %-24s%s\n", "specular", rgb(l.specular).c_str());
  }
  out += indent + formatText("%-26s%s\n", "sum (before the clamp)", rgb(t.unclamped).c_str());
}

void rendererText(const scene::RendererExplanation& e, std::string& out) {
  out += std::string("\n") + title(e.renderer) + "\n";
  if (e.history.empty()) {
    out += "  no triangle covers the pixel centre: background\n";
  } else {
    out +=
        formatText("  %zu fragment%s cover%s the pixel centre, in draw order:\n", e.history.size(),
                   e.history.size() == 1 ? "" : "s", e.history.size() == 1 ? "s" : "");
    for (std::size_t i = 0; i < e.history.size(); ++i) {
      const bool won = static_cast<int>(i) == e.winner;
      out += formatText("  %s triangle %-8d depth %.9g%s\n", won ? "->" : "  ",
                        e.history[i].triangle, e.history[i].depth, won ? "   visible" : "");
    }
  }
  if (e.covered) {
    out += "  why         " + e.why + "\n";
    out += formatText("  visible     triangle %d of object %d \"%s\", vertices a %u, b %u, c %u\n",
                      e.triangle, e.object, e.objectName.c_str(), e.vertices[0], e.vertices[1],
                      e.vertices[2]);
    const glm::dvec3& b = e.barycentrics;
    out += formatText("  barycentric a %.9g  b %.9g  c %.9g  (sum %.9g)\n", b.x, b.y, b.z,
                      b.x + b.y + b.z);
    out += formatText("  depth       %.9g\n", e.depth);
    out += "  position    " + vecText(e.position) + "\n";
    out += formatText("  normal      %s, length %.7g\n", vecText(e.normalRaw).c_str(),
                      glm::length(e.normalRaw));
    out += "              " + vecText(e.normal) + " normalised\n";
    out += "  colour      " + vecText(e.color) + "\n";
    for (const std::string& note : e.notes) out += wrapped("  note        ", note);
    if (e.terms || !e.vertexTerms.empty())
      out += formatText("  %-28s%11s %11s %11s\n", "", "R", "G", "B");
    if (e.terms) termsText(*e.terms, "  ", out);
    for (std::size_t k = 0; k < e.vertexTerms.size(); ++k) {
      out += formatText("  at vertex %c (%u):\n", "abc"[k % 3], e.vertices[k % 3]);
      termsText(e.vertexTerms[k], "    ", out);
    }
  }
  out += "  value       " + valueText(e.value) + "\n";
}

std::string agreementText(const ExplainReport& r) {
  std::string out = "\nvalues\n";
  for (const scene::RendererExplanation& e : r.renderers) {
    out +=
        formatText("  %-9s %.9g %.9g %.9g", e.renderer.c_str(), e.value[0], e.value[1], e.value[2]);
    if (&e != &r.renderers.front()) {
      const scene::RendererExplanation& first = r.renderers.front();
      double d = 0.0;
      for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(double(e.value[c]) - first.value[c]));
      out += d == 0.0 ? formatText("   = %s", first.renderer.c_str())
                      : formatText("   %s - %s: max %.3g", first.renderer.c_str(),
                                   e.renderer.c_str(), d);
    }
    out += "\n";
  }
  if (!r.match) return out;
  const PixelMatch& m = *r.match;
  const std::array<float, 4>& u = m.user.value;
  out += formatText("\nyour pixel (%s): %.9g %.9g %.9g", m.user.file.c_str(), u[0], u[1], u[2]);
  if (m.user.eightBit)
    out += formatText("  (8-bit %d %d %d)", eightBit(u[0]), eightBit(u[1]), eightBit(u[2]));
  out += "\n";
  const std::string within = m.user.eightBit ? "within 1/255" : "bit for bit";
  if (!m.equalTo.empty()) {
    std::string names;
    for (const std::string& n : m.equalTo) names += (names.empty() ? "" : ", ") + n;
    return out + "  equals " + names + " (" + within + ")\n";
  }
  out += "  equals no renderer (" + within + "):";
  for (std::size_t i = 0; i < m.distances.size() && i < r.renderers.size(); ++i)
    out += formatText(" %s off by %.3g%s", r.renderers[i].renderer.c_str(), m.distances[i],
                      i + 1 < m.distances.size() ? "," : "");
  out += "\n";
  if (m.closest) {
    const TermRemoval& c = *m.closest;
    out += formatText("  closest with one term left out: %s without %s, %s, off by %.3g%s\n",
                      c.renderer.c_str(), c.without.c_str(), vecText(c.value).c_str(), c.distance,
                      c.distance <= m.tolerance ? " (a match: your render lacks it)" : "");
  }
  return out;
}

}  // namespace

std::string explainOptionsText(const scene::RenderOptions& o) {
  const char* visibility = o.visibility == scene::Visibility::ZBuffer ? "z-buffer" : "painter";
  return std::string(scene::shadingName(o.shading)) + " shading, " + visibility + ", " +
         scene::wordOf(scene::kInterpolationWords, o.interpolation) + ", terms " +
         scene::termsWord(o.terms) + ", " + scene::wordOf(scene::kCoordinatesWords, o.coordinates) +
         " frame, " + scene::wordOf(scene::kPlanesWords, o.planes) + " planes";
}

std::string explainText(const ExplainReport& r) {
  std::string out = formatText("phongdiff explain: pixel (%d, %d) of %s, %dx%d, row 0 at the top\n",
                               r.x, r.y, r.scene.c_str(), r.width, r.height);
  out += "  " + r.options + "\n";
  if (!r.glDescription.empty())
    out += "  GL: " + madeByText(r.glDescription, r.glProvenance) + "\n";
  for (const scene::RendererExplanation& e : r.renderers) rendererText(e, out);
  return out + agreementText(r);
}

}  // namespace phongdiff::report
