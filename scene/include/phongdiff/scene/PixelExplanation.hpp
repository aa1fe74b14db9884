#pragma once
// What one renderer did at one pixel (`phongdiff explain`, docs/explain.md): the
// fragments that covered its centre, the visible one, its interpolants and the terms of
// the illumination model. Values are in double whatever the renderer's arithmetic (a
// float converts exactly); `value` is the pixel as the renderer's image holds it.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace phongdiff::scene {

// One evaluated light (PhongModel.hpp's observer): L, N.L, R.V, the attenuation factor
// and the light's two contributions to I, att * intensity * (kd c max(N.L, 0)) and
// att * intensity * ks (R.V)^n.
struct LightTerms {
  int light = 0;  // index into Scene::lights
  glm::dvec3 L{0.0};
  double nDotL = 0.0;
  double rDotV = 0.0;
  double attenuation = 0.0;
  glm::dvec3 diffuse{0.0};
  glm::dvec3 specular{0.0};
};

// The model at one point: ambient, each light, the sum before clamping.
struct ShadingTerms {
  glm::dvec3 ambient{0.0};
  std::vector<LightTerms> lights;
  glm::dvec3 unclamped{0.0};
};

// A fragment of the pixel history: a set-up triangle whose coverage holds the pixel
// centre, with the depth the visibility test saw.
struct HistoryFragment {
  std::int32_t triangle = -1;  // scene-wide id (Image::primitive)
  double depth = 0.0;          // window depth in [0, 1]
};

struct RendererExplanation {
  std::string renderer;  // "software", "gl" or "oracle"
  bool covered = false;
  std::vector<HistoryFragment> history;  // in draw order
  int winner = -1;                       // index into history, -1 when not covered
  std::string why;                       // why that fragment is visible
  std::int32_t triangle = -1;
  int object = -1;  // index into Scene::objects
  std::string objectName;
  std::array<std::uint32_t, 3> vertices{0, 0, 0};  // the triangle's a, b, c (mesh indices)
  glm::dvec3 barycentrics{0.0};                    // of a, b, c, perspective-correct
  double depth = 0.0;
  glm::dvec3 position{0.0};                // world space (the render frame's origin added back)
  glm::dvec3 normalRaw{0.0};               // interpolated, before normalisation
  glm::dvec3 normal{0.0};                  // after
  glm::dvec3 color{0.0};                   // surface colour (gouraud: the interpolated lit colour)
  std::optional<ShadingTerms> terms;       // at the pixel (phong) or the centroid (flat)
  std::vector<ShadingTerms> vertexTerms;   // gouraud: at a, b, c
  std::vector<std::string> notes;          // what is not reported, and why
  std::array<float, 4> value{0, 0, 0, 0};  // RGBA as the image holds it
};

}  // namespace phongdiff::scene
