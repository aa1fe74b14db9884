in Phong {
  PHONGDIFF_INTERP vec3 position;
  PHONGDIFF_INTERP vec3 normal;
  PHONGDIFF_INTERP vec3 color;
} fragmentIn;

uniform vec3 uEye;

void main() {
  writeOutputs(
      phongShade(fragmentIn.position, safeNormalize(fragmentIn.normal), fragmentIn.color, uEye));
}
