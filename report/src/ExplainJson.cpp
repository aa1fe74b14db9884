#include "phongdiff/report/ExplainReport.hpp"

namespace phongdiff::report {

namespace {

using nlohmann::json;

json vec(const glm::dvec3& v) {
  return json::array({v.x, v.y, v.z});
}

json termsJson(const scene::ShadingTerms& t) {
  json lights = json::array();
  for (const scene::LightTerms& l : t.lights)
    lights.push_back({{"light", l.light},
                      {"L", vec(l.L)},
                      {"n_dot_l", l.nDotL},
                      {"r_dot_v", l.rDotV},
                      {"attenuation", l.attenuation},
                      {"diffuse", vec(l.diffuse)},
                      {"specular", vec(l.specular)}});
  return {{"ambient", vec(t.ambient)}, {"lights", lights}, {"unclamped", vec(t.unclamped)}};
}

json rendererJson(const scene::RendererExplanation& e) {
  json j;
  j["covered"] = e.covered;
  json history = json::array();
  for (const scene::HistoryFragment& f : e.history)
    history.push_back({{"triangle", f.triangle}, {"depth", f.depth}});
  j["history"] = history;
  j["value"] = json::array({e.value[0], e.value[1], e.value[2], e.value[3]});
  j["notes"] = e.notes;
  for (const char* key : {"winner", "why", "triangle", "object", "object_index", "vertices",
                          "barycentrics", "depth", "position", "normal", "normal_unnormalized",
                          "color", "ambient", "lights", "unclamped", "vertex_terms"})
    j[key] = nullptr;
  if (!e.covered) return j;
  j["winner"] = e.winner;
  j["why"] = e.why;
  j["triangle"] = e.triangle;
  j["object"] = e.objectName;
  j["object_index"] = e.object;
  j["vertices"] = e.vertices;
  j["barycentrics"] = vec(e.barycentrics);
  j["depth"] = e.depth;
  j["position"] = vec(e.position);
  j["normal"] = vec(e.normal);
  j["normal_unnormalized"] = vec(e.normalRaw);
  j["color"] = vec(e.color);
  if (e.terms) {
    const json t = termsJson(*e.terms);
    for (const char* key : {"ambient", "lights", "unclamped"}) j[key] = t[key];
  }
  if (!e.vertexTerms.empty()) {
    json v = json::array();
    for (const scene::ShadingTerms& t : e.vertexTerms) v.push_back(termsJson(t));
    j["vertex_terms"] = v;
  }
  return j;
}

}  // namespace

json explainJson(const ExplainReport& r) {
  json j;
  j["pixel"] = {{"x", r.x}, {"y", r.y}};
  j["size"] = {{"width", r.width}, {"height", r.height}};
  j["scene"] = r.scene;
  j["options"] = r.options;
  json renderers = json::object();
  for (const scene::RendererExplanation& e : r.renderers) renderers[e.renderer] = rendererJson(e);
  if (renderers.contains("gl") && !r.glDescription.empty()) {
    renderers["gl"]["description"] = r.glDescription;
    addProvenance(renderers["gl"], r.glProvenance);
  }
  j["renderers"] = renderers;
  j["image"] = nullptr;
  if (r.match) {
    const PixelMatch& m = *r.match;
    json closest = nullptr;
    if (m.closest)
      closest = {{"renderer", m.closest->renderer},
                 {"without", m.closest->without},
                 {"value", vec(m.closest->value)},
                 {"distance", m.closest->distance}};
    json distances = json::object();
    for (std::size_t i = 0; i < r.renderers.size() && i < m.distances.size(); ++i)
      distances[r.renderers[i].renderer] = m.distances[i];
    j["image"] = {{"file", m.user.file},   {"value", m.user.value},  {"tolerance", m.tolerance},
                  {"equal_to", m.equalTo}, {"distances", distances}, {"closest", closest}};
  }
  return j;
}

}  // namespace phongdiff::report
