// Pass-through stage for softpipe only. Measured on Mesa 22.3 softpipe: a fragment
// shader that reads gl_PrimitiveID with no geometry shader draws nothing, while one
// fed by a geometry shader works. The values pass unchanged; llvmpipe skips this stage.
// explain's weights variant (PHONGDIFF_EXPLAIN_WEIGHTS) always has it: it adds the
// barycentrics and, for gouraud, passes the terms of vertex uExplainVertex on.
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

#if defined(PHONGDIFF_PROBE)
void copyVaryings(int k) {}
#elif defined(PHONGDIFF_GOURAUD)
in Gouraud {
  PHONGDIFF_INTERP vec3 color;
  smooth vec4 colorW;
} vertexIn[];
out Gouraud {
  PHONGDIFF_INTERP vec3 color;
  smooth vec4 colorW;
} geometryOut;
void copyVaryings(int k) {
  geometryOut.color = vertexIn[k].color;
  geometryOut.colorW = vertexIn[k].colorW;
}
#else
in Phong {
  PHONGDIFF_INTERP vec3 position;
  PHONGDIFF_INTERP vec3 normal;
  PHONGDIFF_INTERP vec3 color;
  smooth vec3 positionW;
  smooth vec3 normalW;
  smooth vec3 colorW;
  smooth float w;
} vertexIn[];
out Phong {
  PHONGDIFF_INTERP vec3 position;
  PHONGDIFF_INTERP vec3 normal;
  PHONGDIFF_INTERP vec3 color;
  smooth vec3 positionW;
  smooth vec3 normalW;
  smooth vec3 colorW;
  smooth float w;
} geometryOut;
void copyVaryings(int k) {
  geometryOut.position = vertexIn[k].position;
  geometryOut.normal = vertexIn[k].normal;
  geometryOut.color = vertexIn[k].color;
  geometryOut.positionW = vertexIn[k].positionW;
  geometryOut.normalW = vertexIn[k].normalW;
  geometryOut.colorW = vertexIn[k].colorW;
  geometryOut.w = vertexIn[k].w;
}
#endif

#ifdef PHONGDIFF_EXPLAIN_WEIGHTS
PHONGDIFF_INTERP out vec3 gBarycentric;
#ifdef PHONGDIFF_AFFINE
smooth out vec4 gBarycentricW;
#endif
#endif
#if defined(PHONGDIFF_EXPLAIN_WEIGHTS) && defined(PHONGDIFF_GOURAUD)
in vec4 vExplainTerms0[], vExplainTerms1[], vExplainTerms2[];
flat out vec4 gVertexTerms0, gVertexTerms1, gVertexTerms2;
#endif

void main() {
  for (int k = 0; k < 3; ++k) {
    copyVaryings(k);
#ifdef PHONGDIFF_EXPLAIN_WEIGHTS
    gBarycentric = vec3(k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0);
#ifdef PHONGDIFF_AFFINE
    gBarycentricW = vec4(gBarycentric * gl_in[k].gl_Position.w, gl_in[k].gl_Position.w);
#endif
#endif
#if defined(PHONGDIFF_EXPLAIN_WEIGHTS) && defined(PHONGDIFF_GOURAUD)
    for (int j = 0; j < 3; ++j) {
      if (j == uExplainVertex) {
        gVertexTerms0 = vExplainTerms0[j];
        gVertexTerms1 = vExplainTerms1[j];
        gVertexTerms2 = vExplainTerms2[j];
      }
    }
#endif
    gl_PrimitiveID = gl_PrimitiveIDIn;
    gl_Position = gl_in[k].gl_Position;
    EmitVertex();
  }
  EndPrimitive();
}
