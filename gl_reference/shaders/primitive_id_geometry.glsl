// Pass-through stage for softpipe only. Measured on Mesa 22.3 softpipe: a fragment
// shader that reads gl_PrimitiveID with no geometry shader draws nothing, while one
// fed by a geometry shader works. The values pass unchanged; llvmpipe skips this stage.
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

#if defined(PHONGDIFF_PROBE)
void copyVaryings(int k) {}
#elif defined(PHONGDIFF_GOURAUD)
in Gouraud {
  PHONGDIFF_INTERP vec3 color;
} vertexIn[];
out Gouraud {
  PHONGDIFF_INTERP vec3 color;
} geometryOut;
void copyVaryings(int k) {
  geometryOut.color = vertexIn[k].color;
}
#else
in Phong {
  PHONGDIFF_INTERP vec3 position;
  PHONGDIFF_INTERP vec3 normal;
  PHONGDIFF_INTERP vec3 color;
} vertexIn[];
out Phong {
  PHONGDIFF_INTERP vec3 position;
  PHONGDIFF_INTERP vec3 normal;
  PHONGDIFF_INTERP vec3 color;
} geometryOut;
void copyVaryings(int k) {
  geometryOut.position = vertexIn[k].position;
  geometryOut.normal = vertexIn[k].normal;
  geometryOut.color = vertexIn[k].color;
}
#endif

void main() {
  for (int k = 0; k < 3; ++k) {
    copyVaryings(k);
    gl_PrimitiveID = gl_PrimitiveIDIn;
    gl_Position = gl_in[k].gl_Position;
    EmitVertex();
  }
  EndPrimitive();
}
