#include "phongdiff/gl_reference/GlOptions.hpp"

#include <charconv>
#include <cstdlib>

#include "phongdiff/core/InputError.hpp"

namespace phongdiff::gl_reference {

namespace {

// A word read from the environment: its faults name the variable.
template <typename Parse>
auto fromEnvironment(const char* variable, Parse parse) -> std::optional<decltype(parse(""))> {
  const char* value = std::getenv(variable);
  if (value == nullptr || *value == '\0') return std::nullopt;
  try {
    return parse(value);
  } catch (const core::InputError& e) {
    throw core::InputError(std::string(variable) + ": " + e.what());
  }
}

std::string quoted(const std::string& word) {
  return "'" + (word.size() <= 40 ? word : word.substr(0, 24) + "...") + "'";
}

}  // namespace

bool osmesaBuiltIn() {
#ifdef PHONGDIFF_HAVE_OSMESA
  return true;
#else
  return false;
#endif
}

std::string platformName(GlPlatform platform) {
  return platform == GlPlatform::Osmesa ? "osmesa" : "egl";
}

std::string deviceName(const GlDevice& device) {
  switch (device.kind) {
    case GlDevice::Kind::Software:
      return "software";
    case GlDevice::Kind::Surfaceless:
      return "surfaceless";
    case GlDevice::Kind::Index:
      break;
  }
  return std::to_string(device.index);
}

GlOptions glOptionsWith(GlBackend backend) {
  GlOptions o;
  o.backend = backend;
  return o;
}

GlPlatformChoice parseGlPlatform(const std::string& word) {
  if (word == "osmesa") return GlPlatformChoice::Osmesa;
  if (word == "egl") return GlPlatformChoice::Egl;
  if (word == "auto") return GlPlatformChoice::Auto;
  throw core::InputError("expected osmesa, egl or auto, got " + quoted(word));
}

GlDevice parseGlDevice(const std::string& word) {
  if (word == "software") return {GlDevice::Kind::Software, 0};
  if (word == "surfaceless") return {GlDevice::Kind::Surfaceless, 0};
  int index = -1;
  const auto r = std::from_chars(word.data(), word.data() + word.size(), index);
  if (word.empty() || r.ec != std::errc() || r.ptr != word.data() + word.size() || index < 0)
    throw core::InputError("expected a device index (0, 1, ...), software or surfaceless, got " +
                           quoted(word));
  return {GlDevice::Kind::Index, index};
}

GlTarget resolveGlOptions(const GlOptions& options) {
  const GlPlatformChoice choice = options.platform
                                      ? *options.platform
                                      : fromEnvironment("PHONGDIFF_GL_PLATFORM", parseGlPlatform)
                                            .value_or(GlPlatformChoice::Auto);
  GlTarget target;
  target.backend = options.backend;
  target.platform = choice == GlPlatformChoice::Osmesa ? GlPlatform::Osmesa
                    : choice == GlPlatformChoice::Egl  ? GlPlatform::Egl
                    : osmesaBuiltIn()                  ? GlPlatform::Osmesa
                                                       : GlPlatform::Egl;
  target.device = options.device
                      ? *options.device
                      : fromEnvironment("PHONGDIFF_GL_DEVICE", parseGlDevice).value_or(GlDevice{});
  if (target.platform == GlPlatform::Osmesa && target.device.kind != GlDevice::Kind::Software)
    throw core::InputError("the EGL device " + deviceName(target.device) +
                           " was asked for, but the GL platform is osmesa; expected the "
                           "platform egl with an EGL device");
  return target;
}

}  // namespace phongdiff::gl_reference
