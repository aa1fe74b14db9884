#pragma once
// An OpenGL 3.3 core context on an EGL display (EglDisplays.hpp), current with no
// surface at all (EGL_KHR_surfaceless_context): we draw only into our own FBOs.
#include "EglLibrary.hpp"
#include "GlContext.hpp"

namespace phongdiff::gl_reference {

class EglContext final : public GlContext {
 public:
  // Throws GlError when libEGL is missing, the device is not there, cannot make an
  // OpenGL 3.3 core context, or its display already runs the other backend.
  EglContext(const GlDevice& device, GlBackend backend);
  ~EglContext() override;

 private:
  void bind() override;
  void release() override;
  Loader loader() const override;

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace phongdiff::gl_reference
