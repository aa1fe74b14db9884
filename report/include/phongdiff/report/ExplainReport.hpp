#pragma once
// `phongdiff explain`: one pixel as each renderer made it, with the user's pixel when
// given, written as readable text or as JSON (docs/explain.md).
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "phongdiff/report/PixelMatch.hpp"
#include "phongdiff/report/Provenance.hpp"
#include "phongdiff/scene/PixelExplanation.hpp"
#include "phongdiff/scene/RenderOptions.hpp"

namespace phongdiff::report {

struct ExplainReport {
  int x = 0, y = 0;  // row 0 at the top
  int width = 0, height = 0;
  std::string scene;                                  // the scene's name
  std::string options;                                // e.g. "phong shading, z-buffer, perspective"
  std::vector<scene::RendererExplanation> renderers;  // software, gl, oracle (those run)
  std::optional<PixelMatch> match;                    // --image
  // What made the GL values: the GL renderer's description and provenance keys (its
  // platform and device), "" and none when GL did not run.
  std::string glDescription;
  ProvenanceKeys glProvenance;
};

// ExplainReport::options for a render with `options`: "phong shading, z-buffer,
// perspective, terms ambient,diffuse,specular, lookat frame, llvmpipe planes".
std::string explainOptionsText(const scene::RenderOptions& options);

// The text explain prints: per renderer the history, the visible triangle, its
// interpolants, the terms and the value; then how the values and the user's pixel agree.
std::string explainText(const ExplainReport& report);

// {"pixel": {x, y}, "size", "scene", "options", "renderers": {software, gl, oracle: {covered,
// history, winner, why, triangle, object, object_index, vertices, barycentrics, depth,
// position, normal, normal_unnormalized, color, ambient, lights: [{light, L, n_dot_l,
// r_dot_v, attenuation, diffuse, specular}], unclamped, vertex_terms, notes, value}},
// "image": {file, value, equal_to, distances, closest}}; absent values are null. The gl
// entry also has "description" and the provenance keys (gl_platform, gl_device, ...).
nlohmann::json explainJson(const ExplainReport& report);

}  // namespace phongdiff::report
