#pragma once
// The Phong reflection model (docs/gl_reference.md): the one C++ definition, instantiated
// in float (software renderer) and double (oracle). The GLSL twin is
// gl_reference/shaders/phong_model.glsl and reads line for line the same.
#include <cmath>
#include <limits>
#include <vector>

#include <glm/glm.hpp>

#include "phongdiff/scene/RenderOptions.hpp"
#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::scene {

template <typename T>
using Vec3 = glm::vec<3, T, glm::defaultp>;

template <typename T>
struct PhongLight {
  Vec3<T> position;
  Vec3<T> intensity;
  Vec3<T> attenuation;  // (kc, kl, kq); (1, 0, 0) means none
  int sceneIndex = 0;   // index into Scene::lights (lights of intensity 0 are left out)
};

// Everything the model needs that does not vary per point, with the terms that
// the scene cannot produce already switched off (so they are never computed).
template <typename T>
struct PhongTerms {
  Vec3<T> ambient;  // ka * Ia, or 0 when the ambient term is off
  Vec3<T> kd;
  Vec3<T> ks;
  T n;
  bool useAmbient;
  bool useDiffuse;
  bool useSpecular;
  ModelRules rules;  // the model's rules, or the mistake that diagnose reproduces
  std::vector<PhongLight<T>> lights;
};

// What phongShade computes on its way, for `phongdiff explain`. The default observer
// does nothing and compiles away; an observer never changes the result.
struct NoPhongObserver {
  template <typename V>
  void ambient(const V&) {}
  // One call per light that is evaluated: L, N.L, R.V (N.H under the half-vector rule),
  // the attenuation factor, and lit = kd c max(N.L, 0) (diffuse) and ks (R.V)^n
  // (specular) before the factor att * intensity is applied.
  template <typename V, typename S>
  void light(const PhongLight<S>&, const V&, S, S, S, const V&, const V&) {}
  template <typename V>
  void unclamped(const V&) {}
};

// Decide once per object which terms can contribute: a term switched off by the
// user, ka*Ia == 0, kd == 0, ks == 0 or no lights is not computed at all.
template <typename T>
PhongTerms<T> makePhongTerms(const Material& m, const Scene& s, const Terms& terms,
                             const ModelRules& rules = {}) {
  PhongTerms<T> t;
  t.rules = rules;
  const glm::dvec3 a = m.ka * s.ambient;
  t.ambient = Vec3<T>(a);
  t.kd = Vec3<T>(m.kd);
  t.ks = Vec3<T>(m.ks);
  t.n = static_cast<T>(m.n);
  t.useAmbient = terms.ambient && a != glm::dvec3(0.0);
  bool anyLight = false;
  for (std::size_t i = 0; i < s.lights.size(); ++i) {
    const Light& l = s.lights[i];
    if (l.intensity == glm::dvec3(0.0)) continue;  // contributes nothing
    anyLight = true;
    const Attenuation att = l.attenuation.value_or(Attenuation{});
    t.lights.push_back({Vec3<T>(l.position), Vec3<T>(l.intensity),
                        Vec3<T>(T(att.kc), T(att.kl), T(att.kq)), static_cast<int>(i)});
  }
  t.useDiffuse = terms.diffuse && anyLight && m.kd != glm::dvec3(0.0);
  t.useSpecular = terms.specular && anyLight && m.ks != glm::dvec3(0.0);
  if (!t.useDiffuse && !t.useSpecular) t.lights.clear();
  return t;
}

// x^n with x^0 = 1, also for x = 0 (std::pow already does this; GLSL does not).
template <typename T>
T phongPower(T x, T n) {
  return n == T(0) ? T(1) : std::pow(x, n);
}

// Per-pixel normal renormalisation with the documented rule for a zero vector:
// it stays zero (no diffuse or specular), never NaN. Used by every renderer.
// When dot(v, v) leaves the normal float range (a face normal cross(b - a, c - a) of
// edges beyond ~1e9 or below ~1e-9: its square goes as edge^4), v is first divided by
// its largest component; a vector whose components are not normal floats (0, denormal,
// NaN: GL flushes denormals) stays zero.
template <typename T>
Vec3<T> safeNormalize(Vec3<T> v) {
  constexpr T lo = std::numeric_limits<T>::min(), hi = std::numeric_limits<T>::max();
  const T len2 = glm::dot(v, v);
  if (len2 >= lo && len2 <= hi) return v / std::sqrt(len2);
  if (!(len2 >= T(0))) return Vec3<T>(T(0));  // NaN
  const T m = glm::max(glm::max(std::abs(v.x), std::abs(v.y)), std::abs(v.z));
  if (!(m >= lo && m <= hi)) return Vec3<T>(T(0));
  const Vec3<T> u = v / m;
  return u / std::sqrt(glm::dot(u, u));
}

// I at point p with unit normal N (or the zero vector: then only ambient),
// surface colour c, eye e. Returns clamp(I, 0, 1) (unless t.rules.clamp is off).
template <typename T, typename Observer = NoPhongObserver>
Vec3<T> phongShade(const PhongTerms<T>& t, Vec3<T> p, Vec3<T> N, Vec3<T> c, Vec3<T> e,
                   Observer&& observe = {}) {
  Vec3<T> I(T(0));
  if (t.useAmbient) I += t.ambient * c;
  observe.ambient(I);
  if (!t.lights.empty()) {
    const Vec3<T> V = safeNormalize(e - p);  // eye on the surface: no highlight
    for (const PhongLight<T>& light : t.lights) {
      const Vec3<T> toLight = light.position - p;
      const T d = glm::length(toLight);
      if (d == T(0)) continue;  // light on the surface: direction undefined, no contribution
      const Vec3<T> L = toLight / d;
      // The denominator is floored at 1e-20 (the factor capped at 1e20): it underflows to 0
      // in float when kc = 0 and d is tiny, and 1 / 0 would make the pixel inf or NaN.
      const T att = T(1) / glm::max(light.attenuation.x + light.attenuation.y * d +
                                        light.attenuation.z * d * d,
                                    T(1e-20));
      const T NdotL = glm::dot(N, L);
      Vec3<T> diffuse(T(0)), specular(T(0));
      T RdotV(0);
      if (t.useDiffuse) diffuse = t.kd * c * glm::max(NdotL, T(0));
      if (t.useSpecular && (NdotL > T(0) || !t.rules.specularGate)) {
        if (t.rules.specular == Specular::Reflection) {
          const Vec3<T> R = T(2) * NdotL * N - L;
          RdotV = glm::dot(R, V);
        } else {
          RdotV = glm::dot(N, safeNormalize(L + V));  // Blinn: N.H
        }
        specular = t.ks * phongPower(glm::max(RdotV, T(0)), t.n);
      }
      observe.light(light, L, NdotL, RdotV, att, diffuse, specular);
      I += att * light.intensity * (diffuse + specular);
    }
  }
  observe.unclamped(I);
  if (!t.rules.clamp) return I;
  return glm::clamp(I, Vec3<T>(T(0)), Vec3<T>(T(1)));
}

}  // namespace phongdiff::scene
