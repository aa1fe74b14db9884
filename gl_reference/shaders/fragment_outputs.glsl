// The two colour attachments of our FBO: shaded colour (RGBA32F, alpha 1 = covered)
// and the global triangle id (R32I, cleared to -1 for the background).
layout(location = 0) out vec4 oColor;
layout(location = 1) out int oTriangle;

uniform int uIdOffset;   // global id of this draw call's first triangle (scene order)
uniform bool uUseIdMap;  // painter order: the index buffer is permuted, ids come from uIdMap
uniform int uIdMapBase;  // position of this draw call's first triangle in the painter order
uniform isamplerBuffer uIdMap;

void writeOutputs(vec3 color) {
  oColor = vec4(color, 1.0);
  oTriangle = uUseIdMap ? texelFetch(uIdMap, uIdMapBase + gl_PrimitiveID).r
                        : uIdOffset + gl_PrimitiveID;
}
