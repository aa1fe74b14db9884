#pragma once
// The phongShade observer (PhongModel.hpp) that `phongdiff explain` passes: it keeps the
// terms in a ShadingTerms. Each light's contributions are the factor the model applies,
// att * intensity, times what the observer is given.
#include "phongdiff/scene/PhongModel.hpp"
#include "phongdiff/scene/PixelExplanation.hpp"

namespace phongdiff::scene {

struct TermRecorder {
  ShadingTerms* out;
  template <typename V>
  void ambient(const V& I) {
    out->ambient = glm::dvec3(I);
  }
  template <typename V, typename S>
  void light(const PhongLight<S>& light, const V& L, S nDotL, S rDotV, S att, const V& diffuse,
             const V& specular) {
    const V factor = att * light.intensity;
    out->lights.push_back({light.sceneIndex, glm::dvec3(L), double(nDotL), double(rDotV),
                           double(att), glm::dvec3(factor * diffuse),
                           glm::dvec3(factor * specular)});
  }
  template <typename V>
  void unclamped(const V& I) {
    out->unclamped = glm::dvec3(I);
  }
};

}  // namespace phongdiff::scene
