// Phong: world position, normal and colour are interpolated; shading is per pixel.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColor;

uniform mat4 uMVP;

out Phong {
  PHONGDIFF_INTERP vec3 position;
  PHONGDIFF_INTERP vec3 normal;
  PHONGDIFF_INTERP vec3 color;
} vertexOut;

void main() {
  vertexOut.position = aPosition;
  vertexOut.normal = aNormal;
  vertexOut.color = aColor;
  gl_Position = uMVP * vec4(aPosition, 1.0);
}
