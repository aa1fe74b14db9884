// The two colour attachments of our FBO: shaded colour (RGBA32F, alpha 1 = covered)
// and the global triangle id (R32I, cleared to -1 for the background).
layout(location = 0) out vec4 oColor;
layout(location = 1) out int oTriangle;

uniform int uIdOffset;   // global id of this draw call's first triangle (scene order)
uniform bool uUseIdMap;  // painter order: the index buffer is permuted, ids come from uIdMap
uniform int uIdMapBase;  // position of this draw call's first triangle in the painter order
uniform isamplerBuffer uIdMap;

// Affine mode (PHONGDIFF_AFFINE): where a clipped edge reaches the eye, draw's
// screen-space t for noperspective varyings is not finite and llvmpipe's varyings are
// NaN (docs/rasterization.md, section 2). There the fragment shaders take the same
// screen-linear value from perspective-correct varyings instead: (a w) / w interpolated
// perspective-correctly is a interpolated linearly on the screen, and GL clips those
// with the finite clip-space t. Everywhere else the noperspective value is used as is.
bool allFinite(vec3 v) {
  return !any(isnan(v)) && !any(isinf(v));
}

#ifdef PHONGDIFF_EXPLAIN
// explain's attachments 2-5 (explain_uniforms.glsl).
layout(location = 2) out vec4 oExplain0;
layout(location = 3) out vec4 oExplain1;
layout(location = 4) out vec4 oExplain2;
layout(location = 5) out vec4 oExplain3;
#ifdef PHONGDIFF_EXPLAIN_WEIGHTS
// The weights variant's geometry stage gives each vertex of the scene triangle its unit
// weight, so these are its barycentrics as the varyings use them (perspective-correct,
// or screen-linear in affine mode), also on a clipped piece (GL clips after it). Only
// this variant has the stage: on llvmpipe it moves the varyings by a few ulp.
PHONGDIFF_INTERP in vec3 gBarycentric;
#ifdef PHONGDIFF_AFFINE
smooth in vec4 gBarycentricW;  // (weights w, w): the affine fallback, as for the varyings
#endif
#endif

// uExplainLight -2: (position, depth), (normal before normalisation, 0), (colour, 0);
// otherwise the three terms t0, t1, t2 of phong_model.glsl's explainTerms.
void writeExplain(vec3 position, vec3 normal, vec3 color, vec4 t0, vec4 t1, vec4 t2) {
  if (uExplainLight == -2) {
    oExplain0 = vec4(position, gl_FragCoord.z);
    oExplain1 = vec4(normal, 0.0);
    oExplain2 = vec4(color, 0.0);
  } else {
    oExplain0 = t0;
    oExplain1 = t1;
    oExplain2 = t2;
  }
  vec3 weights = vec3(0.0);
#ifdef PHONGDIFF_EXPLAIN_WEIGHTS
  weights = gBarycentric;
#ifdef PHONGDIFF_AFFINE
  if (!allFinite(weights)) weights = gBarycentricW.xyz / gBarycentricW.w;
#endif
#endif
  oExplain3 = vec4(weights, 0.0);
}
#endif

void writeOutputs(vec3 color) {
  oColor = vec4(color, 1.0);
  oTriangle = uUseIdMap ? texelFetch(uIdMap, uIdMapBase + gl_PrimitiveID).r
                        : uIdOffset + gl_PrimitiveID;
#ifdef PHONGDIFF_PEEL
  // Peeling the pixel history: of the fragments after uPeelAfter in the draw order the
  // depth test keeps the first drawn (depth = draw position, exact below 2^24), and
  // attachment 2 records its real depth and draw position.
  int drawIndex = uUseIdMap ? uIdMapBase + gl_PrimitiveID : uIdOffset + gl_PrimitiveID;
  if (drawIndex <= uPeelAfter) discard;
  gl_FragDepth = float(drawIndex - uPeelAfter - 1) * (1.0 / 16777216.0);
  oExplain0 = vec4(gl_FragCoord.z, float(drawIndex), 0.0, 0.0);
#endif
}
