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

void writeOutputs(vec3 color) {
  oColor = vec4(color, 1.0);
  oTriangle = uUseIdMap ? texelFetch(uIdMap, uIdMapBase + gl_PrimitiveID).r
                        : uIdOffset + gl_PrimitiveID;
}
