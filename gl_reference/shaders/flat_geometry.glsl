// One colour per triangle: the model at the centroid, with the unit face normal
// cross(b - a, c - a) and the mean vertex colour, all in float.
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in vec3 vPosition[];
in vec3 vColor[];

uniform vec3 uEye;

flat out vec3 gColor;

void main() {
  vec3 centre = (vPosition[0] + vPosition[1] + vPosition[2]) / 3.0;
  vec3 N = safeNormalize(cross(vPosition[1] - vPosition[0], vPosition[2] - vPosition[0]));
  vec3 c = (vColor[0] + vColor[1] + vColor[2]) / 3.0;
  vec3 color = phongShade(centre, N, c, uEye);
  for (int k = 0; k < 3; ++k) {
    gColor = color;
    gl_PrimitiveID = gl_PrimitiveIDIn;  // the fragment shader's id, as without a geometry shader
    gl_Position = gl_in[k].gl_Position;
    EmitVertex();
  }
  EndPrimitive();
}
