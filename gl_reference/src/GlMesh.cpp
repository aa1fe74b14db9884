#include "GlMesh.hpp"

#include "GlContext.hpp"

namespace phongdiff::gl_reference {

namespace {

// v[i] - offset in double, then cast to float: the frame's rule (scene::movedShell), as the
// software renderer converts its vertices, without a moved copy of the mesh.
std::vector<float> toFloat(const std::vector<glm::dvec3>& v, glm::dvec3 offset = glm::dvec3(0.0)) {
  std::vector<float> out;
  out.reserve(v.size() * 3);
  for (const glm::dvec3& a : v) {
    const glm::dvec3 p = a - offset;
    out.push_back(static_cast<float>(p.x));
    out.push_back(static_cast<float>(p.y));
    out.push_back(static_cast<float>(p.z));
  }
  return out;
}

std::vector<std::uint32_t> flatten(const scene::Mesh& mesh,
                                   const std::vector<std::uint32_t>& triangles) {
  std::vector<std::uint32_t> out;
  out.reserve(triangles.size() * 3);
  for (std::uint32_t t : triangles) {
    for (int k = 0; k < 3; ++k) out.push_back(mesh.triangles[t][k]);
  }
  return out;
}

GLuint makeIndexBuffer(const std::vector<std::uint32_t>& indices) {
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffer);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
               GL_STATIC_DRAW);
  return buffer;
}

}  // namespace

GlMesh::GlMesh(const scene::Mesh& mesh, glm::dvec3 origin) : triangleCount_(mesh.triangles.size()) {
  const std::vector<float> attributes[3] = {
      toFloat(mesh.positions, origin), toFloat(mesh.normals),
      mesh.colors.empty() ? std::vector<float>(3 * mesh.positions.size(), 1.0f)
                          : toFloat(mesh.colors)};
  glGenVertexArrays(1, &vertexArray_);
  glBindVertexArray(vertexArray_);
  glGenBuffers(3, buffers_);
  for (GLuint location = 0; location < 3; ++location) {
    glBindBuffer(GL_ARRAY_BUFFER, buffers_[location]);
    glBufferData(GL_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(attributes[location].size() * sizeof(float)),
                 attributes[location].data(), GL_STATIC_DRAW);
    glVertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(location);
  }
  std::vector<std::uint32_t> all(mesh.triangles.size());
  for (std::uint32_t t = 0; t < all.size(); ++t) all[t] = t;
  indices_ = makeIndexBuffer(flatten(mesh, all));  // recorded in the vertex array
  glBindVertexArray(0);
  checkGl("GlMesh upload");
}

GlMesh::~GlMesh() {
  glDeleteVertexArrays(1, &vertexArray_);
  glDeleteBuffers(3, buffers_);
  glDeleteBuffers(1, &indices_);
  if (painterIndices_ != 0) glDeleteBuffers(1, &painterIndices_);
}

void GlMesh::setPainterOrder(const scene::Mesh& mesh, const std::vector<std::uint32_t>& triangles) {
  glBindVertexArray(0);  // keep the vertex array's own index buffer binding
  if (painterIndices_ != 0) glDeleteBuffers(1, &painterIndices_);
  painterIndices_ = makeIndexBuffer(flatten(mesh, triangles));
  checkGl("GlMesh painter order");
}

void GlMesh::draw() const {
  glBindVertexArray(vertexArray_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(triangleCount_ * 3), GL_UNSIGNED_INT, nullptr);
}

void GlMesh::drawPainter(std::size_t first, std::size_t count) const {
  glBindVertexArray(vertexArray_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, painterIndices_);
  const auto offset = static_cast<std::uintptr_t>(first * 3 * sizeof(std::uint32_t));
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(count * 3), GL_UNSIGNED_INT,
                 reinterpret_cast<const void*>(offset));
}

}  // namespace phongdiff::gl_reference
