in Phong {
  PHONGDIFF_INTERP vec3 position;
  PHONGDIFF_INTERP vec3 normal;
  PHONGDIFF_INTERP vec3 color;
  smooth vec3 positionW;
  smooth vec3 normalW;
  smooth vec3 colorW;
  smooth float w;
} fragmentIn;

uniform vec3 uEye;

void main() {
  vec3 position = fragmentIn.position;
  vec3 normal = fragmentIn.normal;
  vec3 color = fragmentIn.color;
#ifdef PHONGDIFF_AFFINE
  if (!allFinite(position) || !allFinite(normal) || !allFinite(color)) {
    position = fragmentIn.positionW / fragmentIn.w;
    normal = fragmentIn.normalW / fragmentIn.w;
    color = fragmentIn.colorW / fragmentIn.w;
  }
#endif
  vec3 shaded = phongShade(position, safeNormalize(normal), color, uEye);
#ifdef PHONGDIFF_EXPLAIN
  writeExplain(position, normal, color, explainTerms[0], explainTerms[1], explainTerms[2]);
#endif
  writeOutputs(shaded);
}
