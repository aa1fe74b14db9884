#include "OsmesaLibrary.hpp"

#include <dlfcn.h>

#include <string>

#include "phongdiff/gl_reference/GlError.hpp"

namespace phongdiff::gl_reference {

namespace {

// dlerror()'s message; the second call frees glibc's copy of it (a thread-local buffer
// that LeakSanitizer without thread-local roots, scripts/test.sh, reports as a leak).
std::string reason() {
  const char* e = dlerror();
  const std::string text = e ? e : "unknown reason";
  (void)dlerror();
  return text;
}

template <typename F>
F symbol(void* handle, const char* name) {
  void* p = dlsym(handle, name);
  if (!p) throw GlError(std::string("libOSMesa has no ") + name + ": " + reason());
  return reinterpret_cast<F>(p);
}

OsmesaLibrary open() {
  // PHONGDIFF_OSMESA_SONAME: the soname of the library found at configure time.
  void* handle = dlopen(PHONGDIFF_OSMESA_SONAME, RTLD_NOW | RTLD_LOCAL);
  if (!handle)
    throw GlError(std::string("cannot load ") + PHONGDIFF_OSMESA_SONAME +
                  " (Debian package libosmesa6): " + reason());
  OsmesaLibrary l{};
  l.createContextAttribs =
      symbol<decltype(l.createContextAttribs)>(handle, "OSMesaCreateContextAttribs");
  l.makeCurrent = symbol<decltype(l.makeCurrent)>(handle, "OSMesaMakeCurrent");
  l.destroyContext = symbol<decltype(l.destroyContext)>(handle, "OSMesaDestroyContext");
  l.getProcAddress = symbol<decltype(l.getProcAddress)>(handle, "OSMesaGetProcAddress");
  return l;
}

}  // namespace

const OsmesaLibrary& osmesa() {
  static const OsmesaLibrary kLibrary = open();  // thread-safe; retried after a throw
  return kLibrary;
}

}  // namespace phongdiff::gl_reference
