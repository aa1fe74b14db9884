#include "EglContext.hpp"

#include "EglDisplays.hpp"
#include "phongdiff/gl_reference/GlError.hpp"

namespace phongdiff::gl_reference {

namespace {

std::string placeOf(const GlDevice& device, const EglDisplay& d) {
  return device.kind == GlDevice::Kind::Index
             ? "EGL device " + std::to_string(device.index) + " (" + d.detail + ")"
             : d.detail;
}

// Without EGL_KHR_no_config_context a context needs a config, though it never draws
// into a surface of that config.
EGLConfig configFor(const EglLibrary& l, const EglDisplay& d, const std::string& place) {
  if (hasExtension(d.extensions, "EGL_KHR_no_config_context") ||
      hasExtension(d.extensions, "EGL_MESA_configless_context"))
    return EGL_NO_CONFIG_KHR;
  const EGLint attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!l.chooseConfig(d.handle, attributes, &config, 1, &count) || count < 1)
    throw GlError(place + " has no EGL config for OpenGL");
  return config;
}

}  // namespace

EglContext::EglContext(const GlDevice& device, GlBackend backend) : GlContext(GlPlatform::Egl) {
  const EglLibrary& l = egl();
  const EglDisplay d = eglDisplay(device, backend);
  const std::string place = placeOf(device, d);
  if (!hasExtension(d.extensions, "EGL_KHR_surfaceless_context"))
    throw GlError(place +
                  " cannot make a context current without a surface "
                  "(no EGL_KHR_surfaceless_context)");
  if (!l.bindApi(EGL_OPENGL_API))
    throw GlError(place + " has no desktop OpenGL (eglBindAPI: " + eglErrorName(l.getError()) +
                  ")");
  const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                               3,
                               EGL_CONTEXT_MINOR_VERSION,
                               3,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK,
                               EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                               EGL_NONE};
  display_ = d.handle;
  context_ = l.createContext(display_, configFor(l, d, place), EGL_NO_CONTEXT, attributes);
  if (context_ == EGL_NO_CONTEXT)
    throw GlError(place + " cannot make an OpenGL 3.3 core context (eglCreateContext: " +
                  eglErrorName(l.getError()) + ")");
  GlContextInfo info;
  info.platform = GlPlatform::Egl;
  info.device = deviceName(device);
  info.deviceDetail = d.detail;
  info.backend = d.backend;
  try {
    finishSetup(info);
  } catch (...) {
    releaseIfCurrent();
    l.destroyContext(display_, context_);
    throw;
  }
}

EglContext::~EglContext() {
  releaseIfCurrent();
  egl().destroyContext(display_, context_);
}

void EglContext::bind() {
  const EglLibrary& l = egl();
  (void)l.bindApi(EGL_OPENGL_API);  // per thread: this thread may not have bound it yet
  if (!l.makeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
    throw GlError("eglMakeCurrent failed: " + eglErrorName(l.getError()));
}

void EglContext::release() {
  egl().makeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

GlContext::Loader EglContext::loader() const {
  return {egl().getProcAddress, "eglGetProcAddress"};
}

}  // namespace phongdiff::gl_reference
