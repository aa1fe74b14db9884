// Flat: the geometry shader shades each triangle once.
layout(location = 0) in vec3 aPosition;
layout(location = 2) in vec3 aColor;

uniform mat4 uMVP;

out vec3 vPosition;
out vec3 vColor;

void main() {
  vPosition = aPosition;
  vColor = aColor;
  gl_Position = uMVP * vec4(aPosition, 1.0);
}
