#pragma once
// What made a GL image (docs/gl_reference.md, "Provenance"): the platform, the device and
// the driver's own strings. Outputs record it beside the renderer's description.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "phongdiff/gl_reference/GlBackend.hpp"
#include "phongdiff/gl_reference/GlOptions.hpp"

namespace phongdiff::gl_reference {

struct GlContextInfo {
  GlPlatform platform = GlPlatform::Egl;
  // "software" (OSMesa, or EGL's software device found by its extension), "surfaceless",
  // or the index of an EGL device as asked for.
  std::string device;
  // What the device is: "Mesa's software device (EGL_MESA_device_software)", a DRM node
  // such as "/dev/dri/renderD128", "Mesa's surfaceless platform"; "" for OSMesa.
  std::string deviceDetail;
  std::optional<GlBackend> backend;       // Mesa's software driver; none on a GPU
  std::string vendor, renderer, version;  // GL_VENDOR, GL_RENDERER, GL_VERSION

  // {"gl_platform", "egl"}, {"gl_device", "software"}, {"gl_device_detail", ...},
  // {"gl_backend", "llvmpipe"} (absent on a GPU), {"gl_vendor", ...}, {"gl_renderer", ...},
  // {"gl_version", ...}: the keys the JSON outputs add (docs/metrics.md).
  std::vector<std::pair<std::string, std::string>> keys() const;
  // "EGL, software device" / "OSMesa" / "EGL, device 1 (/dev/dri/renderD128)", for captions.
  std::string placeText() const;
};

}  // namespace phongdiff::gl_reference
