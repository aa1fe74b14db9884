// The GLSL twin of scene/include/phongdiff/scene/PhongModel.hpp; keep the two
// line for line the same. The uniforms are one scene::PhongTerms<float> per object,
// made by scene::makePhongTerms<float>, so both sides switch the same terms off. The
// C++ ModelRules (mistakes that diagnose reproduces) are not here: GL draws the model.
uniform vec3 uAmbient;  // ka * Ia, or 0 when the ambient term is off
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uN;
uniform bool uUseAmbient;
uniform bool uUseDiffuse;
uniform bool uUseSpecular;
uniform int uLightCount;  // 0 when neither diffuse nor specular is used
// The lights in one std140 uniform block (ShadingProgram fills it; .w unused): plain
// uniform arrays would hold only a few dozen lights, the block holds kMaxLights.
layout(std140) uniform PhongLights {
  vec4 uLightPosition[PHONGDIFF_MAX_LIGHTS];
  vec4 uLightIntensity[PHONGDIFF_MAX_LIGHTS];
  vec4 uLightAttenuation[PHONGDIFF_MAX_LIGHTS];  // (kc, kl, kq); (1, 0, 0) means none
};

#ifdef PHONGDIFF_EXPLAIN
// What phongShade saw, for explain (explain_uniforms.glsl): for uExplainLight = -1
// (ambient, 0), (I before the clamp, 0), (N, 0); for light i (L, N.L), (diffuse, R.V),
// (specular, att), with att > 0 exactly when the light was evaluated.
vec4 explainTerms[3] = vec4[3](vec4(0.0), vec4(0.0), vec4(0.0));
#endif

#ifdef PHONGDIFF_ACCURATE_POW
// x^n for n != 0 with the accuracy of std::pow (RenderOptions::glslPow): llvmpipe's
// pow is exp2(n log2 x) and the ~1e-7 error of its log2 near x = 1 is multiplied by n.
// There ln x = 2 atanh(s), s = (x - 1) / (x + 1): x - 1 is exact on [0.5, 1] and
// |s| <= 1/3, so 7 terms of the series reach 1e-8.
float powerOf(float x, float n) {
  if (x <= 0.5) return pow(x, n);
  float s = (x - 1.0) / (x + 1.0);
  float s2 = s * s;
  float series = 1.0 + s2 * (1.0 / 3.0 + s2 * (1.0 / 5.0 + s2 * (1.0 / 7.0 + s2 * (1.0 / 9.0 +
                 s2 * (1.0 / 11.0 + s2 * (1.0 / 13.0))))));
  return exp2(n * (2.0 * s * series) * 1.4426950408889634);
}
#else
float powerOf(float x, float n) { return pow(x, n); }
#endif

// x^n with x^0 = 1, also for x = 0 (GLSL leaves pow(0, 0) undefined).
float phongPower(float x, float n) {
  return n == 0.0 ? 1.0 : powerOf(x, n);
}

// A zero vector stays zero (no diffuse or specular), never NaN. When dot(v, v) leaves
// the normal float range, v is first divided by its largest component; a vector whose
// components are not normal floats (0, denormal, NaN) stays zero.
vec3 safeNormalize(vec3 v) {
  const float lo = 1.17549435e-38, hi = 3.40282347e38;
  float len2 = dot(v, v);
  if (len2 >= lo && len2 <= hi) return v / sqrt(len2);
  if (!(len2 >= 0.0)) return vec3(0.0);  // NaN
  float m = max(max(abs(v.x), abs(v.y)), abs(v.z));
  if (!(m >= lo && m <= hi)) return vec3(0.0);
  vec3 u = v / m;
  return u / sqrt(dot(u, u));
}

// I at point p with unit normal N (or the zero vector: then only ambient),
// surface colour c, eye e. Returns clamp(I, 0, 1).
vec3 phongShade(vec3 p, vec3 N, vec3 c, vec3 e) {
  vec3 I = vec3(0.0);
  if (uUseAmbient) I += uAmbient * c;
#ifdef PHONGDIFF_EXPLAIN
  if (uExplainLight == -1) {
    explainTerms[0] = vec4(I, 0.0);
    explainTerms[2] = vec4(N, 0.0);
  }
#endif
  if (uLightCount > 0) {
    vec3 V = safeNormalize(e - p);  // eye on the surface: no highlight
    for (int i = 0; i < uLightCount; ++i) {
      vec3 toLight = uLightPosition[i].xyz - p;
      float d = length(toLight);
      if (d == 0.0) continue;  // light on the surface: direction undefined, no contribution
      vec3 L = toLight / d;
      // The denominator is floored at 1e-20 (the factor capped at 1e20): it underflows to 0
      // in float when kc = 0 and d is tiny, and 1 / 0 would make the pixel inf or NaN.
      float att = 1.0 / max(uLightAttenuation[i].x + uLightAttenuation[i].y * d +
                                uLightAttenuation[i].z * d * d,
                            1e-20);
      float NdotL = dot(N, L);
      vec3 diffuse = vec3(0.0), specular = vec3(0.0);
      float RdotV = 0.0;
      if (uUseDiffuse) diffuse = uKd * c * max(NdotL, 0.0);
      if (uUseSpecular && NdotL > 0.0) {
        vec3 R = 2.0 * NdotL * N - L;
        RdotV = dot(R, V);
        specular = uKs * phongPower(max(RdotV, 0.0), uN);
      }
#ifdef PHONGDIFF_EXPLAIN
      if (i == uExplainLight) {
        explainTerms[0] = vec4(L, NdotL);
        explainTerms[1] = vec4(diffuse, RdotV);
        explainTerms[2] = vec4(specular, att);
      }
#endif
      I += att * uLightIntensity[i].xyz * (diffuse + specular);
    }
  }
#ifdef PHONGDIFF_EXPLAIN
  if (uExplainLight == -1) explainTerms[1] = vec4(I, 0.0);
#endif
  return clamp(I, vec3(0.0), vec3(1.0));
}
