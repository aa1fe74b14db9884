#pragma once
// The Phong reflection model (docs/model.md): the one C++ definition, for a lane
// type (Lanes.hpp): float (software renderer), double (oracle), eight floats (Float8.hpp,
// the vector shading pass). The GLSL twin gl_reference/shaders/phong_model.glsl reads
// line for line the same, with a select() here where GLSL branches on a per-pixel value
// (d == 0, the N.L gate).
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "phongdiff/scene/Lanes.hpp"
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
  // (S is the lane type: for Float8 lanes the calls compile away all the same.)
  template <typename Light, typename V, typename S>
  void light(const Light&, const V&, const S&, const S&, const S&, const V&, const V&) {}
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

// Exponents whose x^n is a product of at most this many factors: for them x^n is
// multiplied out (see phongPower).
inline constexpr int kMaxIntegerPower = 1 << 16;

// x^n with x^0 = 1, also for x = 0 (std::pow already does this; GLSL does not). n is
// uniform (one material). Evaluated so that no lane type is less accurate than std::pow
// (docs/simd-shading.md): n = 1 is x and n = 2 is x * x, both correctly rounded; other
// integer n up to kMaxIntegerPower are multiplied out in a wider type where the lane type
// has one (float: double, error below 0.5 ulp + 2^-37 relative, powf's is 0.82 ulp);
// every other n, and every n > 2 in double, is std::pow lane by lane.
template <typename L>
L phongPower(L x, LaneScalar<L> n) {
  using S = LaneScalar<L>;
  if (n == S(0)) return L(S(1));
  if (n == S(1)) return x;
  if (n == S(2)) return x * x;
  if (n > S(2) && n <= S(kMaxIntegerPower) && n == std::floor(n))
    return Lane<L>::integerPower(x, static_cast<unsigned>(n));
  return Lane<L>::pow(x, n);
}

// Per-pixel normal renormalisation with the documented rule for a zero vector:
// it stays zero (no diffuse or specular), never NaN. Used by every renderer.
// When dot(v, v) leaves the normal float range (a face normal cross(b - a, c - a) of
// edges beyond ~1e9 or below ~1e-9: its square goes as edge^4), v is first divided by
// its largest component; a vector whose components are not normal floats (0, denormal,
// NaN: GL flushes denormals) stays zero.
template <typename T>
Vec3<T> safeNormalizeRescaled(Vec3<T> v) {
  constexpr T kLo = std::numeric_limits<T>::min(), kHi = std::numeric_limits<T>::max();
  const T len2 = glm::dot(v, v);
  if (!(len2 >= T(0))) return Vec3<T>(T(0));  // NaN
  const T m = glm::max(glm::max(std::abs(v.x), std::abs(v.y)), std::abs(v.z));
  if (!(m >= kLo && m <= kHi)) return Vec3<T>(T(0));
  const Vec3<T> u = v / m;
  return u / std::sqrt(glm::dot(u, u));
}
template <typename T>
Vec3<T> ScalarLane<T>::rescaled(const Vec3& v, Mask, T) {
  return safeNormalizeRescaled(v);
}

// The same for every lane of L: the rare lanes outside the normal range take the
// one-lane rule above (Lane::rescaled), the others v / sqrt(dot(v, v)).
template <typename L>
LaneVec3<L> safeNormalizeLanes(const LaneVec3<L>& v) {
  using S = LaneScalar<L>;
  using Lanes = Lane<L>;
  constexpr S kLo = std::numeric_limits<S>::min(), kHi = std::numeric_limits<S>::max();
  const L len2 = Lanes::dot(v, v);
  const LaneMask<L> normal = len2 >= kLo && len2 <= kHi;
  if (Lanes::all(normal)) return v / Lanes::sqrt(len2);
  return Lanes::rescaled(v, normal, len2);
}

template <typename T>
Vec3<T> safeNormalize(Vec3<T> v) {
  return safeNormalizeLanes<T>(v);
}

// I at point p with unit normal N (or the zero vector: then only ambient), surface
// colour c, eye e, in every lane of L (one float, one double or Float8). Returns
// clamp(I, 0, 1) (unless t.rules.clamp is off). What differs per lane is decided by
// select(), so all lanes run one instruction stream; what the object decides (its terms,
// lights, exponent, rules) is a branch taken once for all lanes.
template <typename L, typename Observer = NoPhongObserver>
LaneVec3<L> phongShadeLanes(const PhongTerms<LaneScalar<L>>& t, const LaneVec3<L>& p,
                            const LaneVec3<L>& N, const LaneVec3<L>& c, const LaneVec3<L>& e,
                            Observer&& observe = {}) {
  using S = LaneScalar<L>;
  using V = LaneVec3<L>;
  using Lanes = Lane<L>;
  const V zero(L(S(0)));
  V I = zero;
  if (t.useAmbient) I = I + V(t.ambient) * c;
  observe.ambient(I);
  if (!t.lights.empty()) {
    const V toEye = safeNormalizeLanes<L>(e - p);  // eye on the surface: no highlight
    for (const PhongLight<S>& light : t.lights) {
      const V toLight = V(light.position) - p;
      const L d = Lanes::sqrt(Lanes::dot(toLight, toLight));
      // Light on the surface: direction undefined, no contribution.
      const LaneMask<L> lit = d != S(0);
      if (!Lanes::any(lit)) continue;
      const V Ldir = toLight / d;
      // The denominator is floored at 1e-20 (the factor capped at 1e20): it underflows to 0
      // in float when kc = 0 and d is tiny, and 1 / 0 would make the pixel inf or NaN.
      const L att = S(1) / Lanes::max(light.attenuation.x + light.attenuation.y * d +
                                          light.attenuation.z * d * d,
                                      L(S(1e-20)));
      const L NdotL = Lanes::dot(N, Ldir);
      V diffuse = zero, specular = zero;
      L RdotV(S(0));
      if (t.useDiffuse) diffuse = V(t.kd) * c * Lanes::max(NdotL, L(S(0)));
      const LaneMask<L> gate = NdotL > S(0) || !t.rules.specularGate;
      if (t.useSpecular && Lanes::any(gate)) {
        if (t.rules.specular == Specular::Reflection) {
          const V R = S(2) * NdotL * N - Ldir;
          RdotV = Lanes::dot(R, toEye);
        } else {
          RdotV = Lanes::dot(N, safeNormalizeLanes<L>(Ldir + toEye));  // Blinn: N.H
        }
        RdotV = Lanes::select(gate, RdotV, L(S(0)));
        specular =
            Lanes::select(gate, V(t.ks) * phongPower<L>(Lanes::max(RdotV, L(S(0))), t.n), zero);
      }
      observe.light(light, Ldir, NdotL, RdotV, att, diffuse, specular);
      I = Lanes::select(lit, I + att * V(light.intensity) * (diffuse + specular), I);
    }
  }
  observe.unclamped(I);
  if (!t.rules.clamp) return I;
  return Lanes::clamp01(I);
}

// The model in T, one point: the software renderer's float, the oracle's double.
template <typename T, typename Observer = NoPhongObserver>
Vec3<T> phongShade(const PhongTerms<T>& t, Vec3<T> p, Vec3<T> N, Vec3<T> c, Vec3<T> e,
                   Observer&& observe = {}) {
  return phongShadeLanes<T>(t, p, N, c, e, std::forward<Observer>(observe));
}

}  // namespace phongdiff::scene
