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
  // needs the context current; throws GlError. explainAttachments: that many more RGBA32F
  // colour attachments from 2 on (`phongdiff explain`).
  Framebuffer(int width, int height, int explainAttachments = 0);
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
  // Pixel (x, y), GL row order: colour 0, the id, then each explain attachment's RGBA.
  struct Pixel {
    std::vector<float> color;
    std::int32_t triangle = -1;
    std::vector<std::vector<float>> explain;
  };
  Pixel readPixel(int x, int y) const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_;
  int height_;
  GLuint framebuffer_ = 0;
  GLuint color_ = 0;
  GLuint ids_ = 0;
  GLuint depth_ = 0;
  std::vector<GLuint> explain_;
};

}  // namespace phongdiff::gl_reference
