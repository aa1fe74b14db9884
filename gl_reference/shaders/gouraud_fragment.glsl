in Gouraud {
  PHONGDIFF_INTERP vec3 color;
  smooth vec4 colorW;
} fragmentIn;

#ifdef PHONGDIFF_EXPLAIN_WEIGHTS
flat in vec4 gVertexTerms0, gVertexTerms1, gVertexTerms2;  // vertex uExplainVertex's
#endif

void main() {
  vec3 color = fragmentIn.color;
#ifdef PHONGDIFF_AFFINE
  if (!allFinite(color)) color = fragmentIn.colorW.xyz / fragmentIn.colorW.w;
#endif
#if defined(PHONGDIFF_EXPLAIN_WEIGHTS)
  writeExplain(vec3(0.0), vec3(0.0), color, gVertexTerms0, gVertexTerms1, gVertexTerms2);
#elif defined(PHONGDIFF_EXPLAIN)
  writeExplain(vec3(0.0), vec3(0.0), color, vec4(0.0), vec4(0.0), vec4(0.0));
#endif
  writeOutputs(color);
}
