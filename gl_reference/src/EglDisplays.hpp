#pragma once
// EGL's devices and displays. Mesa creates a gallium screen per EGL display when the
// display is initialised, with the driver GALLIUM_DRIVER names then (measured: a second
// display initialised after GALLIUM_DRIVER changed runs the other driver, the first keeps
// its own). So each display is initialised once, with the backend of its first context,
// and kept for the life of the process, as OSMesa keeps its screen.
#include <optional>
#include <string>
#include <vector>

#include "EglLibrary.hpp"
#include "phongdiff/gl_reference/GlOptions.hpp"

namespace phongdiff::gl_reference {

// One device of eglQueryDevicesEXT.
struct EglDeviceEntry {
  int index = 0;
  EGLDeviceEXT handle = nullptr;
  std::string extensions;  // the device's own (eglQueryDeviceStringEXT)
  bool software = false;   // EGL_MESA_device_software
  std::string detail;      // "Mesa's software device (...)", a DRM node, or the extensions
};

// Every device EGL lists; empty when it cannot enumerate them (no
// EGL_EXT_device_enumeration or EGL_EXT_platform_device). Throws GlError without libEGL.
std::vector<EglDeviceEntry> eglDevices();

// Why eglDevices() is empty, or "" when it is not.
std::string eglEnumerationMissing();

struct EglDisplay {
  EGLDisplay handle = EGL_NO_DISPLAY;
  bool software = false;             // Mesa's software renderer draws
  std::optional<GlBackend> backend;  // its driver, when software
  std::string detail;                // what the device is (GlContextInfo::deviceDetail)
  std::string extensions;            // the display's
};

// The initialised display of `device`. Software is the software device, or the
// surfaceless platform where there is none to enumerate. Throws GlError: no libEGL, no
// such device, no display, a GPU asked for softpipe, or the display already runs the
// other backend.
EglDisplay eglDisplay(const GlDevice& device, GlBackend backend);

}  // namespace phongdiff::gl_reference
