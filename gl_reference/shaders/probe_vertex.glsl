// Probes (GlProbe): positions are given directly in normalised device coordinates.
layout(location = 0) in vec2 aNdc;

void main() {
  gl_Position = vec4(aNdc, 0.0, 1.0);
}
