#pragma once
// libOSMesa opened on first use, not linked: it brings Mesa's LLVM (about 400,000
// relocations), which every phongdiff process paid for at start-up although most
// commands (compare, regress of software cases, any bad option) never draw with GL.
#include <GL/osmesa.h>

namespace phongdiff::gl_reference {

struct OsmesaLibrary {
  decltype(&OSMesaCreateContextAttribs) createContextAttribs;
  decltype(&OSMesaMakeCurrent) makeCurrent;
  decltype(&OSMesaDestroyContext) destroyContext;
  decltype(&OSMesaGetProcAddress) getProcAddress;
};

// The library, opened once per process and never closed (Mesa keeps its gallium screen
// until exit). Throws GlError naming the library and dlerror()'s reason when it or one of
// the four functions cannot be found.
const OsmesaLibrary& osmesa();

}  // namespace phongdiff::gl_reference
