#include "EglDisplays.hpp"

#include <map>
#include <mutex>

#include "GalliumScreen.hpp"
#include "ScopedEnvironment.hpp"
#include "phongdiff/gl_reference/GlError.hpp"

namespace phongdiff::gl_reference {

namespace {

constexpr int kSurfaceless = -1;  // the key of the surfaceless display

std::string deviceString(const EglLibrary& l, EGLDeviceEXT device, EGLint name) {
  if (!l.queryDeviceString) return "";
  const char* s = l.queryDeviceString(device, name);
  if (!s) (void)l.getError();
  return s ? s : "";
}

std::string detailOf(const EglLibrary& l, const EglDeviceEntry& d) {
  if (d.software) return "Mesa's software device (EGL_MESA_device_software)";
  if (hasExtension(d.extensions, "EGL_EXT_device_drm_render_node")) {
    const std::string node = deviceString(l, d.handle, EGL_DRM_RENDER_NODE_FILE_EXT);
    if (!node.empty()) return node;
  }
  if (hasExtension(d.extensions, "EGL_EXT_device_drm")) {
    const std::string node = deviceString(l, d.handle, EGL_DRM_DEVICE_FILE_EXT);
    if (!node.empty()) return node;
  }
  return d.extensions.empty() ? "an EGL device" : d.extensions;
}

// Initialised displays by key (a device index, or kSurfaceless), never terminated.
std::map<int, EglDisplay>& displays() {
  static std::map<int, EglDisplay> d;
  return d;
}

std::string devicesText(const std::vector<EglDeviceEntry>& devices) {
  std::string s;
  for (const EglDeviceEntry& d : devices)
    s += (s.empty() ? "" : ", ") + std::to_string(d.index) + ": " + d.detail;
  return s;
}

EGLDisplay platformDisplay(const EglLibrary& l, EGLenum platform, void* native,
                           const std::string& what) {
  if (!l.getPlatformDisplay)
    throw GlError(l.name +
                  " has no eglGetPlatformDisplayEXT (EGL_EXT_platform_base): cannot open " + what);
  const EGLDisplay d = l.getPlatformDisplay(platform, native, nullptr);
  if (d == EGL_NO_DISPLAY)
    throw GlError("eglGetPlatformDisplayEXT failed for " + what + ": " +
                  eglErrorName(l.getError()));
  return d;
}

std::string softwareDeviceMissing() {
  const std::string why = eglEnumerationMissing();
  return why.empty() ? "none among EGL's devices" : why;
}

void requireSoftwareFor(GlBackend backend, const EglDisplay& d, const std::string& what) {
  if (!d.software && backend != GlBackend::Llvmpipe)
    throw GlError("GL backend " + backendName(backend) + " requested on " + what +
                  ", a GPU: the backends are Mesa's software drivers, a GPU runs its own");
}

// Opens and initialises the display of `key`; the caller holds galliumScreenMutex.
EglDisplay initialise(const EglLibrary& l, int key, const GlDevice& asked, GlBackend backend) {
  EglDisplay out;
  std::string what;
  if (key == kSurfaceless) {
    if (!l.hasClientExtension("EGL_MESA_platform_surfaceless"))
      throw GlError(l.name + " offers " +
                    (asked.kind == GlDevice::Kind::Software
                         ? "neither Mesa's software device (" + softwareDeviceMissing() + ") nor "
                         : std::string()) +
                    "Mesa's surfaceless platform (EGL_MESA_platform_surfaceless)");
    what = "Mesa's surfaceless platform";
    out.handle = platformDisplay(l, EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, what);
    out.software = true;
    out.detail = what;
  } else {
    const std::vector<EglDeviceEntry> devices = eglDevices();
    if (devices.empty())
      throw GlError("EGL device " + std::to_string(key) + " requested, but " +
                    eglEnumerationMissing());
    if (key >= static_cast<int>(devices.size()))
      throw GlError("EGL device " + std::to_string(key) + " requested, but EGL lists " +
                    std::to_string(devices.size()) +
                    (devices.size() == 1 ? " device" : " devices") + " (" + devicesText(devices) +
                    ")");
    const EglDeviceEntry& d = devices[static_cast<std::size_t>(key)];
    what = "EGL device " + std::to_string(key) + " (" + d.detail + ")";
    out.handle = platformDisplay(l, EGL_PLATFORM_DEVICE_EXT, d.handle, what);
    out.software = d.software;
    out.detail = d.detail;
  }
  requireSoftwareFor(backend, out, what);
  // The driver is read now, once for this display (the software ones only); surfaceless
  // would take a GPU's render node when there is one.
  std::optional<ScopedEnvironment> driver, software;
  if (out.software) {
    driver.emplace("GALLIUM_DRIVER", backendName(backend));
    if (key == kSurfaceless) software.emplace("LIBGL_ALWAYS_SOFTWARE", "1");
    out.backend = backend;
  }
  EGLint major = 0, minor = 0;
  if (!l.initialize(out.handle, &major, &minor))
    throw GlError("eglInitialize failed for " + what + ": " + eglErrorName(l.getError()));
  const char* extensions = l.queryString(out.handle, EGL_EXTENSIONS);
  out.extensions = extensions ? extensions : "";
  return out;
}

}  // namespace

std::string eglEnumerationMissing() {
  const EglLibrary& l = egl();
  if (!l.queryDevices || !l.queryDeviceString)
    return l.name + " cannot enumerate devices (no EGL_EXT_device_enumeration)";
  if (!l.hasClientExtension("EGL_EXT_platform_device") || !l.getPlatformDisplay)
    return l.name + " cannot open a device's display (no EGL_EXT_platform_device)";
  return eglDevices().empty() ? l.name + " lists no devices" : "";
}

std::vector<EglDeviceEntry> eglDevices() {
  const EglLibrary& l = egl();
  if (!l.queryDevices || !l.queryDeviceString || !l.getPlatformDisplay ||
      !l.hasClientExtension("EGL_EXT_platform_device"))
    return {};
  EGLint count = 0;
  if (!l.queryDevices(0, nullptr, &count) || count <= 0) return {};
  std::vector<EGLDeviceEXT> handles(static_cast<std::size_t>(count));
  if (!l.queryDevices(count, handles.data(), &count)) return {};
  std::vector<EglDeviceEntry> out;
  for (EGLint i = 0; i < count; ++i) {
    EglDeviceEntry d;
    d.index = i;
    d.handle = handles[static_cast<std::size_t>(i)];
    d.extensions = deviceString(l, d.handle, EGL_EXTENSIONS);
    d.software = hasExtension(d.extensions, "EGL_MESA_device_software");
    d.detail = detailOf(l, d);
    out.push_back(std::move(d));
  }
  return out;
}

EglDisplay eglDisplay(const GlDevice& device, GlBackend backend) {
  const EglLibrary& l = egl();
  int key = kSurfaceless;
  if (device.kind == GlDevice::Kind::Index) {
    key = device.index;
  } else if (device.kind == GlDevice::Kind::Software) {
    for (const EglDeviceEntry& d : eglDevices())
      if (d.software) {
        key = d.index;
        break;
      }
  }
  const std::lock_guard<std::mutex> lock(galliumScreenMutex());
  auto& known = displays();
  const auto found = known.find(key);
  if (found == known.end())
    return known.emplace(key, initialise(l, key, device, backend)).first->second;
  const EglDisplay& d = found->second;
  if (d.backend && *d.backend != backend)
    throw GlError("GL backend " + backendName(backend) + " requested, but this process already " +
                  "runs " + d.detail + " on " + backendName(*d.backend) +
                  " (Mesa picks the gallium driver once per EGL display): use a separate process");
  requireSoftwareFor(backend, d, d.detail);
  return d;
}

}  // namespace phongdiff::gl_reference
