#pragma once
// One object's mesh on the GPU: float positions (location 0), normals (1) and
// colours (2; white when the mesh has none), cast from double once, and its
// triangles in scene order. For painter visibility a second index buffer holds
// the object's triangles in painter order.
#include <cstdint>
#include <vector>

#include <glad/gl.h>

#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::gl_reference {

class GlMesh {
 public:
  // The mesh moved by -origin (the frame's, scene::frameOrigin) as it is uploaded; needs
  // the context current.
  GlMesh(const scene::Mesh& mesh, glm::dvec3 origin);
  ~GlMesh();
  GlMesh(const GlMesh&) = delete;
  GlMesh& operator=(const GlMesh&) = delete;

  // triangles: indices into mesh.triangles, in the order they are to be drawn.
  void setPainterOrder(const scene::Mesh& mesh, const std::vector<std::uint32_t>& triangles);

  void draw() const;  // every triangle, scene order (gl_PrimitiveID = triangle index)
  // Triangles [first, first + count) of the painter index buffer.
  void drawPainter(std::size_t first, std::size_t count) const;

  std::size_t triangleCount() const { return triangleCount_; }

 private:
  GLuint vertexArray_ = 0;
  GLuint buffers_[3] = {0, 0, 0};  // positions, normals, colours
  GLuint indices_ = 0;
  GLuint painterIndices_ = 0;
  std::size_t triangleCount_ = 0;
};

}  // namespace phongdiff::gl_reference
