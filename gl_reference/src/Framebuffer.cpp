#include "Framebuffer.hpp"

#include <string>

#include "GlContext.hpp"
#include "phongdiff/gl_reference/GlError.hpp"

namespace phongdiff::gl_reference {

namespace {

GLuint makeRenderbuffer(GLenum format, int width, int height) {
  GLuint rb = 0;
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);  // samples 0
  return rb;
}

}  // namespace

Framebuffer::Framebuffer(int width, int height) : width_(width), height_(height) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (width <= 0 || height <= 0 || width > maxSize || height > maxSize) {
    throw GlError("image size " + std::to_string(width) + "x" + std::to_string(height) +
                  " is outside 1.." + std::to_string(maxSize) + " for the GL framebuffer");
  }
  color_ = makeRenderbuffer(GL_RGBA32F, width, height);
  ids_ = makeRenderbuffer(GL_R32I, width, height);
  depth_ = makeRenderbuffer(GL_DEPTH_COMPONENT32F, width, height);
  glGenFramebuffers(1, &framebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, ids_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw GlError("framebuffer RGBA32F + R32I + DEPTH_COMPONENT32F is incomplete (status " +
                  std::to_string(status) + ")");
  }
  checkGl("Framebuffer");
}

Framebuffer::~Framebuffer() {
  glDeleteFramebuffers(1, &framebuffer_);
  const GLuint rbs[] = {color_, ids_, depth_};
  glDeleteRenderbuffers(3, rbs);
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  const GLenum drawBuffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, drawBuffers);
  glViewport(0, 0, width_, height_);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DITHER);
  glDisable(GL_BLEND);
  glDisable(GL_MULTISAMPLE);
  glDisable(GL_SCISSOR_TEST);
  glDepthFunc(GL_LESS);
  glDepthRange(0.0, 1.0);
}

void Framebuffer::clear(glm::vec3 background) const {
  const GLfloat color[] = {background.r, background.g, background.b, 0.0f};
  const GLint noTriangle[] = {-1, 0, 0, 0};
  const GLfloat far = 1.0f;
  glDepthMask(GL_TRUE);
  glClearBufferfv(GL_COLOR, 0, color);
  glClearBufferiv(GL_COLOR, 1, noTriangle);
  glClearBufferfv(GL_DEPTH, 0, &far);
}

std::vector<float> Framebuffer::readColor() const {
  std::vector<float> rgba(static_cast<std::size_t>(width_) * height_ * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, rgba.data());
  checkGl("glReadPixels colour");
  return rgba;
}

std::vector<std::int32_t> Framebuffer::readTriangleIds() const {
  std::vector<std::int32_t> ids(static_cast<std::size_t>(width_) * height_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(0, 0, width_, height_, GL_RED_INTEGER, GL_INT, ids.data());
  checkGl("glReadPixels triangle ids");
  return ids;
}

}  // namespace phongdiff::gl_reference
