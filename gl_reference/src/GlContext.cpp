#include "GlContext.hpp"

#include <atomic>
#include <sstream>
#include <stdexcept>

#include "phongdiff/gl_reference/GlError.hpp"

namespace phongdiff::gl_reference {

std::string backendName(GlBackend backend) {
  return backend == GlBackend::Softpipe ? "softpipe" : "llvmpipe";
}

namespace {

// The context this thread made current last, or none: switching to another platform
// releases it first (EGL would otherwise take its own context for still current and
// skip the switch, measured with glvnd 1.6 and Mesa 22.3).
GlContext*& currentOnThread() {
  thread_local GlContext* current = nullptr;
  return current;
}

// The platform whose getProcAddress filled GLAD's function pointers (one set per
// process): OSMesa's are Mesa's own dispatch, EGL's are glvnd's, which follows only
// EGL's current context.
constexpr int kNoPlatform = -1;
std::atomic<int> gladPlatform{kNoPlatform};

std::string glString(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s ? s : "";
}

}  // namespace

void GlContext::makeCurrent() {
  GlContext*& current = currentOnThread();
  if (current != nullptr && current != this && current->info_.platform != info_.platform)
    current->release();
  bind();
  current = this;
  const int mine = static_cast<int>(info_.platform);
  if (gladPlatform.load() != mine) {
    const Loader l = loader();
    if (gladLoadGL(l.function) == 0)
      throw GlError(std::string("gladLoadGL could not load OpenGL 3.3 core through ") + l.name);
    gladPlatform = mine;
  }
}

void GlContext::releaseIfCurrent() {
  GlContext*& current = currentOnThread();
  if (current != this) return;
  release();
  current = nullptr;
}

void GlContext::finishSetup(const GlContextInfo& info) {
  info_ = info;
  makeCurrent();
  info_.vendor = glString(GL_VENDOR);
  info_.renderer = glString(GL_RENDERER);
  info_.version = glString(GL_VERSION);
  GLint major = 0, minor = 0, profile = 0, blockBytes = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  glGetIntegerv(GL_MAX_UNIFORM_BLOCK_SIZE, &blockBytes);
  maxUniformBlockBytes_ = blockBytes;
  if (major * 10 + minor < 33 || (profile & GL_CONTEXT_CORE_PROFILE_BIT) == 0)
    throw GlError(info_.placeText() + " gives OpenGL '" + info_.version + "' (" + info_.renderer +
                  "); the GL reference needs OpenGL 3.3 core");
  if (info_.backend && info_.renderer.rfind(backendName(*info_.backend), 0) != 0)
    throw GlError("GL backend " + backendName(*info_.backend) + " requested, but GL_RENDERER is '" +
                  info_.renderer + "'");
}

void checkGl(const char* where) {
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    std::ostringstream message;
    message << where << ": GL error 0x" << std::hex << error;
    // Out of memory is the driver's: the render cannot run here. Any other error (an invalid
    // enum, value or operation) is a wrong call of ours.
    if (error == GL_OUT_OF_MEMORY) throw GlError(message.str());
    throw std::logic_error(message.str());
  }
}

}  // namespace phongdiff::gl_reference
