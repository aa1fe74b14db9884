#include "phongdiff/gl_reference/GlSurvey.hpp"

#include <glad/gl.h>

#include <optional>

#include "EglDisplays.hpp"
#include "phongdiff/gl_reference/GlError.hpp"
#include "phongdiff/gl_reference/GlRenderer.hpp"

namespace phongdiff::gl_reference {

namespace {

// Runs the GL reference's constructor on the device: strings when it can, else the reason.
void tryReference(GlPlatform platform, GlBackend backend, GlDeviceSurvey& d) {
  try {
    const GlRenderer r(GlOptions{.platform = platform == GlPlatform::Osmesa
                                                 ? GlPlatformChoice::Osmesa
                                                 : GlPlatformChoice::Egl,
                                 .device = d.device,
                                 .backend = backend});
    d.vendor = r.info().vendor;
    d.renderer = r.info().renderer;
    d.version = r.info().version;
    if (!r.info().deviceDetail.empty()) d.detail = r.info().deviceDetail;
    d.runsReference = true;
  } catch (const GlError& e) {
    d.problem = e.what();
  }
}

// A device that cannot run the reference still has strings: those of its default
// context (compatibility profile on Mesa), made with no attributes.
void readDefaultContextStrings(GlBackend backend, GlDeviceSurvey& d) {
  try {
    const EglLibrary& l = egl();
    const EglDisplay display = eglDisplay(d.device, backend);
    if (!l.bindApi(EGL_OPENGL_API)) return;
    const EGLint none[] = {EGL_NONE};
    const EGLContext c = l.createContext(display.handle, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, none);
    if (c == EGL_NO_CONTEXT) return;
    using GetString = const GLubyte* (*)(GLenum);
    const auto getString = reinterpret_cast<GetString>(l.getProcAddress("glGetString"));
    if (getString && l.makeCurrent(display.handle, EGL_NO_SURFACE, EGL_NO_SURFACE, c)) {
      const auto text = [&](GLenum name) {
        const auto* s = reinterpret_cast<const char*>(getString(name));
        return std::string(s ? s : "");
      };
      d.vendor = text(GL_VENDOR);
      d.renderer = text(GL_RENDERER);
      d.version = text(GL_VERSION);
      l.makeCurrent(display.handle, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    l.destroyContext(display.handle, c);
  } catch (const GlError&) {
    // The problem already says why the device does not run.
  }
}

GlPlatformSurvey surveyOsmesa(GlBackend backend) {
  GlPlatformSurvey p;
  p.platform = GlPlatform::Osmesa;
  p.builtIn = osmesaBuiltIn();
#ifdef PHONGDIFF_OSMESA_SONAME
  p.library = PHONGDIFF_OSMESA_SONAME;
#endif
  if (!p.builtIn) {
    p.problem = "not built in (CMake PHONGDIFF_OSMESA is off, or OSMesa was not found)";
    return p;
  }
  GlDeviceSurvey d;
  d.detail = "Mesa's OSMesa";
  tryReference(GlPlatform::Osmesa, backend, d);
  p.devices.push_back(d);
  return p;
}

GlPlatformSurvey surveyEgl(GlBackend backend) {
  GlPlatformSurvey p;
  p.platform = GlPlatform::Egl;
  p.builtIn = true;
  try {
    const EglLibrary& l = egl();
    p.library = l.name;
    p.extensions = l.clientExtensions;
    for (const EglDeviceEntry& e : eglDevices()) {
      GlDeviceSurvey d;
      d.device = {GlDevice::Kind::Index, e.index};
      d.detail = e.detail;
      p.devices.push_back(d);
    }
    if (l.hasClientExtension("EGL_MESA_platform_surfaceless")) {
      GlDeviceSurvey d;
      d.device = {GlDevice::Kind::Surfaceless, 0};
      d.detail = "Mesa's surfaceless platform";
      p.devices.push_back(d);
    }
  } catch (const GlError& e) {
    p.problem = e.what();
    return p;
  }
  if (p.devices.empty())
    p.problem = eglEnumerationMissing() + ", and it has no surfaceless platform";
  for (GlDeviceSurvey& d : p.devices) {
    tryReference(GlPlatform::Egl, backend, d);
    if (!d.runsReference) readDefaultContextStrings(backend, d);
  }
  return p;
}

}  // namespace

std::vector<GlPlatformSurvey> surveyGl(GlBackend backend) {
  return {surveyOsmesa(backend), surveyEgl(backend)};
}

}  // namespace phongdiff::gl_reference
