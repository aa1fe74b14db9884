flat in vec3 gColor;

#ifdef PHONGDIFF_EXPLAIN
// The centroid, face normal and mean colour (uExplainLight -2) or the terms, from the
// geometry stage that shaded the triangle.
flat in vec4 gExplain0, gExplain1, gExplain2;
#endif

void main() {
#ifdef PHONGDIFF_EXPLAIN
  writeExplain(gExplain0.xyz, gExplain1.xyz, gExplain2.xyz, gExplain0, gExplain1, gExplain2);
#endif
  writeOutputs(gColor);
}
