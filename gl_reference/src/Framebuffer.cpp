#include "Framebuffer.hpp"

#include <stdexcept>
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

Framebuffer::Framebuffer(int width, int height, int explainAttachments)
    : width_(width), height_(height) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  // No image is empty (the loader and setImageSize refuse it): that is a caller's bug; a
  // side above the driver's limit is this driver's, which cannot run the render.
  if (width <= 0 || height <= 0)
    throw std::logic_error("Framebuffer: image size " + std::to_string(width) + "x" +
                           std::to_string(height));
  if (width > maxSize || height > maxSize) {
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
  for (int i = 0; i < explainAttachments; ++i) {
    explain_.push_back(makeRenderbuffer(GL_RGBA32F, width, height));
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, static_cast<GLenum>(GL_COLOR_ATTACHMENT2 + i),
                              GL_RENDERBUFFER, explain_.back());
  }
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
  if (!explain_.empty())
    glDeleteRenderbuffers(static_cast<GLsizei>(explain_.size()), explain_.data());
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  std::vector<GLenum> drawBuffers = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  for (std::size_t i = 0; i < explain_.size(); ++i)
    drawBuffers.push_back(static_cast<GLenum>(GL_COLOR_ATTACHMENT2 + i));
  glDrawBuffers(static_cast<GLsizei>(drawBuffers.size()), drawBuffers.data());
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
  const GLfloat zero[] = {0.0f, 0.0f, 0.0f, 0.0f};
  for (std::size_t i = 0; i < explain_.size(); ++i)
    glClearBufferfv(GL_COLOR, static_cast<GLint>(2 + i), zero);
}

Framebuffer::Pixel Framebuffer::readPixel(int x, int y) const {
  Pixel p;
  p.color.resize(4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(x, y, 1, 1, GL_RGBA, GL_FLOAT, p.color.data());
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(x, y, 1, 1, GL_RED_INTEGER, GL_INT, &p.triangle);
  for (std::size_t i = 0; i < explain_.size(); ++i) {
    std::vector<float>& v = p.explain.emplace_back(4);
    glReadBuffer(static_cast<GLenum>(GL_COLOR_ATTACHMENT2 + i));
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_FLOAT, v.data());
  }
  checkGl("glReadPixels of one pixel");
  return p;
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
