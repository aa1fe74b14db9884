in Gouraud {
  PHONGDIFF_INTERP vec3 color;
  smooth vec4 colorW;
} fragmentIn;

void main() {
  vec3 color = fragmentIn.color;
#ifdef PHONGDIFF_AFFINE
  if (!allFinite(color)) color = fragmentIn.colorW.xyz / fragmentIn.colorW.w;
#endif
  writeOutputs(color);
}
