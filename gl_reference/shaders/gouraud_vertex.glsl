// Gouraud: the model at each vertex; the clamped colours are interpolated.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColor;

uniform mat4 uMVP;
uniform vec3 uEye;

out Gouraud {
  PHONGDIFF_INTERP vec3 color;
  smooth vec4 colorW;  // (color w, w): the affine fallback, see fragment_outputs.glsl
} vertexOut;

#ifdef PHONGDIFF_EXPLAIN
out vec4 vExplainTerms0, vExplainTerms1, vExplainTerms2;  // this vertex's explainTerms
#endif

void main() {
  vertexOut.color = phongShade(aPosition, aNormal, aColor, uEye);
#ifdef PHONGDIFF_EXPLAIN
  vExplainTerms0 = explainTerms[0];
  vExplainTerms1 = explainTerms[1];
  vExplainTerms2 = explainTerms[2];
#endif
  gl_Position = uMVP * vec4(aPosition, 1.0);
  vertexOut.colorW = vec4(vertexOut.color * gl_Position.w, gl_Position.w);
}
