#include "GlContext.hpp"

// glad first: it stands in for <GL/gl.h>, which <GL/osmesa.h> would include.
#include <glad/gl.h>

#include "OsmesaLibrary.hpp"

#include <cstdlib>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "phongdiff/gl_reference/GlError.hpp"

namespace phongdiff::gl_reference {

std::string backendName(GlBackend backend) {
  return backend == GlBackend::Softpipe ? "softpipe" : "llvmpipe";
}

namespace {

// OSMesa creates its gallium screen once per process, reading GALLIUM_DRIVER then;
// later contexts reuse it whatever the variable says (measured, see docs).
std::mutex screenMutex;
std::optional<GlBackend> screenBackend;

std::string glString(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s ? s : "";
}

}  // namespace

GlContext::GlContext(GlBackend backend) : backend_(backend) {
  const std::lock_guard<std::mutex> lock(screenMutex);
  if (screenBackend && *screenBackend != backend) {
    throw GlError("GL backend " + backendName(backend) + " requested, but this process already " +
                  "runs OSMesa on " + backendName(*screenBackend) +
                  " (Mesa picks the gallium driver once per process): use a separate process");
  }
  if (!screenBackend) setenv("GALLIUM_DRIVER", backendName(backend).c_str(), 1);

  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,  // we render into our own FBO with its own depth buffer
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  const OsmesaLibrary& mesa = osmesa();
  context_ = mesa.createContextAttribs(attribs, nullptr);
  if (!context_) throw GlError("OSMesaCreateContextAttribs failed (core profile 3.3, RGBA)");
  screenBackend = backend;  // the screen exists now, whatever happens below

  if (!mesa.makeCurrent(context_, dummy_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
    mesa.destroyContext(context_);
    throw GlError("OSMesaMakeCurrent failed");
  }
  if (gladLoadGL(mesa.getProcAddress) == 0) {
    mesa.destroyContext(context_);
    throw GlError("gladLoadGL could not load OpenGL 3.3 core through OSMesaGetProcAddress");
  }
  renderer_ = glString(GL_RENDERER);
  version_ = glString(GL_VERSION);
  GLint blockBytes = 0;
  glGetIntegerv(GL_MAX_UNIFORM_BLOCK_SIZE, &blockBytes);
  maxUniformBlockBytes_ = blockBytes;
  if (renderer_.rfind(backendName(backend), 0) != 0) {
    mesa.destroyContext(context_);
    throw GlError("GL backend " + backendName(backend) + " requested, but GL_RENDERER is '" +
                  renderer_ + "'");
  }
}

GlContext::~GlContext() {
  osmesa().destroyContext(context_);
}

void GlContext::makeCurrent() {
  if (!osmesa().makeCurrent(context_, dummy_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
    throw GlError("OSMesaMakeCurrent failed");
  }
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
