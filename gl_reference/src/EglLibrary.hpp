#pragma once
// libEGL opened on first use, not linked, as libOSMesa is: a machine without it still
// runs everything but the GL reference on EGL, and processes that never draw with GL
// never load Mesa. The extension functions come through eglGetProcAddress.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <string>

namespace phongdiff::gl_reference {

struct EglLibrary {
  std::string name;  // the library opened (its soname, or PHONGDIFF_EGL_LIBRARY)
  decltype(&eglGetProcAddress) getProcAddress;
  decltype(&eglGetError) getError;
  decltype(&eglQueryString) queryString;
  decltype(&eglInitialize) initialize;
  decltype(&eglBindAPI) bindApi;
  decltype(&eglChooseConfig) chooseConfig;
  decltype(&eglCreateContext) createContext;
  decltype(&eglDestroyContext) destroyContext;
  decltype(&eglMakeCurrent) makeCurrent;
  // EGL_EXT_platform_base, EGL_EXT_device_enumeration, EGL_EXT_device_query: null when
  // the client extensions are missing.
  PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay = nullptr;
  PFNEGLQUERYDEVICESEXTPROC queryDevices = nullptr;
  PFNEGLQUERYDEVICESTRINGEXTPROC queryDeviceString = nullptr;
  std::string clientExtensions;  // eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS)

  bool hasClientExtension(const std::string& name) const;
};

// The library, opened once per process and never closed (Mesa keeps its screens until
// exit). PHONGDIFF_EGL_LIBRARY names another library to open (tests point it at one that
// does not exist). Throws GlError naming the library and dlerror()'s reason when it or
// one of its functions cannot be found.
const EglLibrary& egl();

// "EGL_BAD_MATCH" for eglGetError()'s 0x3009.
std::string eglErrorName(EGLint error);

// Whether the space-separated extension list holds `name`.
bool hasExtension(const std::string& list, const std::string& name);

}  // namespace phongdiff::gl_reference
