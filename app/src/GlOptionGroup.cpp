#include "GlOptionGroup.hpp"

#include "phongdiff/core/InputError.hpp"

namespace phongdiff::app {

namespace gl = gl_reference;

void GlOptionGroup::addTo(CLI::App& cmd) {
  platformOption_ = cmd.add_option("--gl-platform", platform_,
                                   "GL reference platform: osmesa | egl | auto (default: "
                                   "PHONGDIFF_GL_PLATFORM, else auto: OSMesa where built in)");
  deviceOption_ =
      cmd.add_option("--gl-device", device_,
                     "EGL device: N (phongdiff info lists them) | software | surfaceless (default: "
                     "PHONGDIFF_GL_DEVICE, else software)");
}

gl::GlOptions GlOptionGroup::apply() const {
  gl::GlOptions o;
  try {
    if (platformOption_->count() > 0) o.platform = gl::parseGlPlatform(platform_);
  } catch (const core::InputError& e) {
    throw core::InputError(std::string("--gl-platform: ") + e.what());
  }
  try {
    if (deviceOption_->count() > 0) o.device = gl::parseGlDevice(device_);
  } catch (const core::InputError& e) {
    throw core::InputError(std::string("--gl-device: ") + e.what());
  }
  return o;
}

std::string glOptionWords(const gl::GlOptions& o) {
  std::string s;
  if (o.platform) {
    const gl::GlPlatformChoice p = *o.platform;
    s += std::string(" --gl-platform ") + (p == gl::GlPlatformChoice::Osmesa ? "osmesa"
                                           : p == gl::GlPlatformChoice::Egl  ? "egl"
                                                                             : "auto");
  }
  if (o.device) s += " --gl-device " + gl::deviceName(*o.device);
  return s;
}

}  // namespace phongdiff::app
