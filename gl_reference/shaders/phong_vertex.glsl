// Phong: world position, normal and colour are interpolated; shading is per pixel.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColor;

uniform mat4 uMVP;

out Phong {
  PHONGDIFF_INTERP vec3 position;
  PHONGDIFF_INTERP vec3 normal;
  PHONGDIFF_INTERP vec3 color;
  // (position, normal, colour) times w, and w: the affine fallback (fragment_outputs.glsl)
  smooth vec3 positionW;
  smooth vec3 normalW;
  smooth vec3 colorW;
  smooth float w;
} vertexOut;

void main() {
  vertexOut.position = aPosition;
  vertexOut.normal = aNormal;
  vertexOut.color = aColor;
  gl_Position = uMVP * vec4(aPosition, 1.0);
  vertexOut.positionW = aPosition * gl_Position.w;
  vertexOut.normalW = aNormal * gl_Position.w;
  vertexOut.colorW = aColor * gl_Position.w;
  vertexOut.w = gl_Position.w;
}
