// Probes (GlProbe): coverage writes colour 1; an expression probe overwrites the colour
// with PHONGDIFF_PROBE_EXPRESSION, whose inputs come from uIn so that the compiler
// cannot fold them into constants (we measure the driver, not the constant folder).
uniform vec4 uIn;

void main() {
  writeOutputs(vec3(1.0));
#ifdef PHONGDIFF_PROBE_EXPRESSION
  oColor = PHONGDIFF_PROBE_EXPRESSION;
#endif
}
