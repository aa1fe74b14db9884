#pragma once
// Mesa creates a gallium screen per OSMesa process and per EGL display, and picks its
// driver from GALLIUM_DRIVER (LP_NUM_THREADS too) at that moment, never again.
#include <mutex>
#include <string>

#include "phongdiff/gl_reference/GlBackend.hpp"

namespace phongdiff::gl_reference {

// Held while the environment is set and a screen is created: the environment is
// the process's.
std::mutex& galliumScreenMutex();

// GALLIUM_DRIVER = the backend's name, overriding the user's environment.
void setGalliumDriver(GlBackend backend);

}  // namespace phongdiff::gl_reference
