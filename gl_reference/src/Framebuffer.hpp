#pragma once
// Our offscreen target: attachment 0 RGBA32F colour, attachment 1
// R32I triangle id, DEPTH_COMPONENT32F depth; single-sampled, viewport = size.
#include <cstdint>
#include <vector>

#include <glad/gl.h>
#include <glm/glm.hpp>

namespace phongdiff::gl_reference {

class Framebuffer {
 public:
  Framebuffer(int width, int height);  // needs the context current; throws GlError
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  // Binds for drawing and reading and sets the viewport and fixed state:
  // no culling, no dithering, no blending, depth test LESS.
  void bind() const;
  // Colour = background with alpha 0, id = -1, depth = 1.
  void clear(glm::vec3 background) const;
  // Both in GL row order (row 0 at the bottom).
  std::vector<float> readColor() const;
  std::vector<std::int32_t> readTriangleIds() const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_;
  int height_;
  GLuint framebuffer_ = 0;
  GLuint color_ = 0;
  GLuint ids_ = 0;
  GLuint depth_ = 0;
};

}  // namespace phongdiff::gl_reference
