#pragma once
// Where the GL reference runs (docs/gl_reference.md, "Platforms and devices"): OSMesa,
// or EGL on one of its devices (Mesa's software device, a GPU, or the surfaceless
// platform), and which of Mesa's software drivers draws.
#include <optional>
#include <string>

#include "phongdiff/gl_reference/GlBackend.hpp"

namespace phongdiff::gl_reference {

enum class GlPlatform { Osmesa, Egl };

// Auto: OSMesa where it is built in, else EGL.
enum class GlPlatformChoice { Auto, Osmesa, Egl };

// An EGL device. Software: Mesa's software device (EGL_MESA_device_software), or the
// surfaceless platform where EGL cannot enumerate devices. Index: the index-th device
// of eglQueryDevicesEXT (a GPU, or the software device again). Surfaceless: Mesa's
// surfaceless platform with software rendering, whatever devices there are.
struct GlDevice {
  enum class Kind { Software, Index, Surfaceless };
  Kind kind = Kind::Software;
  int index = 0;  // Kind::Index only
  bool operator==(const GlDevice&) const = default;
};

struct GlOptions {
  std::optional<GlPlatformChoice> platform;  // unset: PHONGDIFF_GL_PLATFORM, else Auto
  std::optional<GlDevice> device;            // unset: PHONGDIFF_GL_DEVICE, else Software
  GlBackend backend = GlBackend::Llvmpipe;   // Mesa's software driver (not a GPU's)
};

// The default platform and device with `backend`.
GlOptions glOptionsWith(GlBackend backend);

// What a GlOptions comes to in this build and environment.
struct GlTarget {
  GlPlatform platform = GlPlatform::Egl;
  GlDevice device;  // EGL only
  GlBackend backend = GlBackend::Llvmpipe;
};

// Throws core::InputError for a PHONGDIFF_GL_PLATFORM or PHONGDIFF_GL_DEVICE it cannot
// read. The platform is not checked here: GlRenderer throws GlError when it cannot run.
GlTarget resolveGlOptions(const GlOptions& options);

bool osmesaBuiltIn();  // this build has the OSMesa platform (CMake PHONGDIFF_OSMESA)

std::string platformName(GlPlatform platform);   // "osmesa", "egl"
std::string deviceName(const GlDevice& device);  // "software", "surfaceless", "2"

// The words of the command line and the environment variables. Throw core::InputError
// ("expected osmesa, egl or auto, got 'x'"), naming no option: the caller adds that.
GlPlatformChoice parseGlPlatform(const std::string& word);
GlDevice parseGlDevice(const std::string& word);  // "N" (0, 1, ...), "software", "surfaceless"

}  // namespace phongdiff::gl_reference
