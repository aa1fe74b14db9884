flat in vec3 gColor;

void main() {
  writeOutputs(gColor);
}
