#include "GalliumScreen.hpp"

#include <cstdlib>

namespace phongdiff::gl_reference {

std::mutex& galliumScreenMutex() {
  static std::mutex m;
  return m;
}

void setGalliumDriver(GlBackend backend) {
  setenv("GALLIUM_DRIVER", backendName(backend).c_str(), 1);
}

}  // namespace phongdiff::gl_reference
