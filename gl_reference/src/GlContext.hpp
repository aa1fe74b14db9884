#pragma once
// One GL 3.3 core context of some platform (OsmesaContext, EglContext). We never draw
// into a window, pbuffer or OSMesa buffer, only into our own FBOs, so a context is all
// the renderer needs. GL entry points come through GLAD, loaded with the platform's
// getProcAddress whenever the thread switches to a context of another platform.
#include <memory>
#include <string>

#include <glad/gl.h>

#include "phongdiff/gl_reference/GlContextInfo.hpp"
#include "phongdiff/gl_reference/GlOptions.hpp"

namespace phongdiff::gl_reference {

class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Before any GL call; contexts are current per thread. Throws GlError.
  void makeCurrent();

  const GlContextInfo& info() const { return info_; }
  const std::string& renderer() const { return info_.renderer; }
  const std::string& version() const { return info_.version; }
  // softpipe draws nothing when a fragment shader reads gl_PrimitiveID without a
  // geometry shader (measured), so programs add a pass-through geometry stage there.
  bool needsPrimitiveIdStage() const { return info_.backend == GlBackend::Softpipe; }
  int maxUniformBlockBytes() const { return maxUniformBlockBytes_; }  // GL_MAX_UNIFORM_BLOCK_SIZE

 protected:
  struct Loader {
    GLADloadfunc function;
    const char* name;  // for messages: "OSMesaGetProcAddress"
  };

  explicit GlContext(GlPlatform platform) { info_.platform = platform; }

  // The end of a platform's constructor, its context made: makes it current, reads the
  // strings into `info` (platform, device and backend already filled in), and checks
  // OpenGL 3.3 core and, on Mesa's software drivers, that GL_RENDERER names the backend.
  // Throws GlError; the caller then destroys its context.
  void finishSetup(const GlContextInfo& info);
  // The start of a platform's destructor: releases the context if this thread has it.
  void releaseIfCurrent();

 private:
  virtual void bind() = 0;     // the platform's make-current
  virtual void release() = 0;  // the platform's "no context current" on this thread
  virtual Loader loader() const = 0;

  GlContextInfo info_;
  int maxUniformBlockBytes_ = 0;
};

// Creates the context the target asks for. Throws GlError when the platform is not built
// in, its library is missing, the device is not there or cannot run OpenGL 3.3 core.
std::unique_ptr<GlContext> makeGlContext(const GlTarget& target);

// Throws GlError naming `where` when glGetError reports an error.
void checkGl(const char* where);

}  // namespace phongdiff::gl_reference
