// One colour per triangle: the model at the centroid, with the unit face normal
// cross(b - a, c - a) and the mean vertex colour, all in float.
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in vec3 vPosition[];
in vec3 vColor[];

uniform vec3 uEye;

flat out vec3 gColor;

#ifdef PHONGDIFF_EXPLAIN
flat out vec4 gExplain0, gExplain1, gExplain2;  // see flat_fragment.glsl
#endif
#ifdef PHONGDIFF_EXPLAIN_WEIGHTS
PHONGDIFF_INTERP out vec3 gBarycentric;
#ifdef PHONGDIFF_AFFINE
smooth out vec4 gBarycentricW;
#endif
#endif

void main() {
  vec3 centre = (vPosition[0] + vPosition[1] + vPosition[2]) / 3.0;
  vec3 N = safeNormalize(cross(vPosition[1] - vPosition[0], vPosition[2] - vPosition[0]));
  vec3 c = (vColor[0] + vColor[1] + vColor[2]) / 3.0;
  vec3 color = phongShade(centre, N, c, uEye);
  for (int k = 0; k < 3; ++k) {
    gColor = color;
#ifdef PHONGDIFF_EXPLAIN_WEIGHTS
    gBarycentric = vec3(k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0);
#ifdef PHONGDIFF_AFFINE
    gBarycentricW = vec4(gBarycentric * gl_in[k].gl_Position.w, gl_in[k].gl_Position.w);
#endif
#endif
#ifdef PHONGDIFF_EXPLAIN
    bool interpolants = uExplainLight == -2;
    gExplain0 = interpolants ? vec4(centre, 0.0) : explainTerms[0];
    gExplain1 = interpolants ? vec4(cross(vPosition[1] - vPosition[0], vPosition[2] - vPosition[0]), 0.0)
                             : explainTerms[1];
    gExplain2 = interpolants ? vec4(c, 0.0) : explainTerms[2];
#endif
    gl_PrimitiveID = gl_PrimitiveIDIn;  // the fragment shader's id, as without a geometry shader
    gl_Position = gl_in[k].gl_Position;
    EmitVertex();
  }
  EndPrimitive();
}
