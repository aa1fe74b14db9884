#pragma once
// What the loaders of libOSMesa and libEGL (OsmesaLibrary.cpp, EglLibrary.cpp) share:
// libraries opened at run time with dlopen, so that a machine without them still runs
// the software renderer.
#include <dlfcn.h>

#include <string>

#include "phongdiff/gl_reference/GlError.hpp"

namespace phongdiff::gl_reference {

// dlerror()'s message; the second call frees glibc's copy of it (a thread-local buffer
// that LeakSanitizer without thread-local roots, scripts/test.sh, reports as a leak).
inline std::string dynamicLoadError() {
  const char* e = dlerror();
  const std::string text = e ? e : "unknown reason";
  (void)dlerror();
  return text;
}

// The function `name` of the library `handle` (named `library` in the message), or GlError.
template <typename F>
F requiredSymbol(void* handle, const std::string& library, const char* name) {
  void* p = dlsym(handle, name);
  if (!p) throw GlError(library + " has no " + name + ": " + dynamicLoadError());
  return reinterpret_cast<F>(p);
}

}  // namespace phongdiff::gl_reference
