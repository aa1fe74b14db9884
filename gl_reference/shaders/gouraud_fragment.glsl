in Gouraud {
  PHONGDIFF_INTERP vec3 color;
} fragmentIn;

void main() {
  writeOutputs(fragmentIn.color);
}
