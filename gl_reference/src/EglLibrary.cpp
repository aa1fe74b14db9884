#include "EglLibrary.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <sstream>

#include "DynamicLibrary.hpp"
#include "phongdiff/gl_reference/GlError.hpp"

namespace phongdiff::gl_reference {

namespace {

template <typename F>
F extension(const EglLibrary& l, const char* name) {
  return reinterpret_cast<F>(l.getProcAddress(name));
}

EglLibrary open() {
  const char* chosen = std::getenv("PHONGDIFF_EGL_LIBRARY");
  // PHONGDIFF_EGL_SONAME: the soname of the library found at configure time.
  const std::string name = chosen && *chosen ? chosen : PHONGDIFF_EGL_SONAME;
  void* handle = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle)
    throw GlError("cannot load " + name +
                  " (Debian packages libegl1 and libegl-mesa0): " + dynamicLoadError());
  EglLibrary l{};
  l.name = name;
  l.getProcAddress = requiredSymbol<decltype(l.getProcAddress)>(handle, name, "eglGetProcAddress");
  l.getError = requiredSymbol<decltype(l.getError)>(handle, name, "eglGetError");
  l.queryString = requiredSymbol<decltype(l.queryString)>(handle, name, "eglQueryString");
  l.initialize = requiredSymbol<decltype(l.initialize)>(handle, name, "eglInitialize");
  l.bindApi = requiredSymbol<decltype(l.bindApi)>(handle, name, "eglBindAPI");
  l.chooseConfig = requiredSymbol<decltype(l.chooseConfig)>(handle, name, "eglChooseConfig");
  l.createContext = requiredSymbol<decltype(l.createContext)>(handle, name, "eglCreateContext");
  l.destroyContext = requiredSymbol<decltype(l.destroyContext)>(handle, name, "eglDestroyContext");
  l.makeCurrent = requiredSymbol<decltype(l.makeCurrent)>(handle, name, "eglMakeCurrent");
  // Client extensions need EGL 1.5 or EGL_EXT_client_extensions; without them the query
  // fails with EGL_BAD_DISPLAY and there is no platform but the default.
  const char* client = l.queryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  l.clientExtensions = client ? client : "";
  if (!client) (void)l.getError();
  if (l.hasClientExtension("EGL_EXT_platform_base"))
    l.getPlatformDisplay =
        extension<PFNEGLGETPLATFORMDISPLAYEXTPROC>(l, "eglGetPlatformDisplayEXT");
  if (l.hasClientExtension("EGL_EXT_device_enumeration") ||
      l.hasClientExtension("EGL_EXT_device_base"))
    l.queryDevices = extension<PFNEGLQUERYDEVICESEXTPROC>(l, "eglQueryDevicesEXT");
  if (l.hasClientExtension("EGL_EXT_device_query") || l.hasClientExtension("EGL_EXT_device_base"))
    l.queryDeviceString = extension<PFNEGLQUERYDEVICESTRINGEXTPROC>(l, "eglQueryDeviceStringEXT");
  return l;
}

}  // namespace

bool hasExtension(const std::string& list, const std::string& name) {
  std::istringstream words(list);
  for (std::string w; words >> w;)
    if (w == name) return true;
  return false;
}

bool EglLibrary::hasClientExtension(const std::string& extensionName) const {
  return hasExtension(clientExtensions, extensionName);
}

const EglLibrary& egl() {
  static const EglLibrary kLibrary = open();  // thread-safe; retried after a throw
  return kLibrary;
}

std::string eglErrorName(EGLint error) {
  switch (error) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    default:
      break;
  }
  std::ostringstream s;
  s << "EGL error 0x" << std::hex << error;
  return s.str();
}

}  // namespace phongdiff::gl_reference
