#include "OsmesaLibrary.hpp"

#include <dlfcn.h>

#include <string>

#include "DynamicLibrary.hpp"
#include "phongdiff/gl_reference/GlError.hpp"

namespace phongdiff::gl_reference {

namespace {

const std::string kOsmesaName = "libOSMesa";  // in messages

OsmesaLibrary open() {
  // PHONGDIFF_OSMESA_SONAME: the soname of the library found at configure time.
  void* handle = dlopen(PHONGDIFF_OSMESA_SONAME, RTLD_NOW | RTLD_LOCAL);
  if (!handle)
    throw GlError(std::string("cannot load ") + PHONGDIFF_OSMESA_SONAME +
                  " (Debian package libosmesa6): " + dynamicLoadError());
  OsmesaLibrary l{};
  l.createContextAttribs = requiredSymbol<decltype(l.createContextAttribs)>(
      handle, kOsmesaName, "OSMesaCreateContextAttribs");
  l.makeCurrent = requiredSymbol<decltype(l.makeCurrent)>(handle, kOsmesaName, "OSMesaMakeCurrent");
  l.destroyContext =
      requiredSymbol<decltype(l.destroyContext)>(handle, kOsmesaName, "OSMesaDestroyContext");
  l.getProcAddress =
      requiredSymbol<decltype(l.getProcAddress)>(handle, kOsmesaName, "OSMesaGetProcAddress");
  return l;
}

}  // namespace

const OsmesaLibrary& osmesa() {
  static const OsmesaLibrary kLibrary = open();  // thread-safe; retried after a throw
  return kLibrary;
}

}  // namespace phongdiff::gl_reference
