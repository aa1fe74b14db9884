// GlOptions: the words of --gl-platform and --gl-device, the environment variables, and
// what auto comes to in this build (docs/gl_reference.md, "Platforms and devices").
#include <cstdlib>
#include <optional>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/gl_reference/GlOptions.hpp"

namespace phongdiff::gl_reference {
namespace {

using testing::HasSubstr;

// Sets (or unsets, for nullopt) an environment variable for one test.
class Environment {
 public:
  Environment(const char* name, std::optional<std::string> value) : name_(name) {
    if (const char* old = std::getenv(name)) before_ = old;
    if (value)
      setenv(name, value->c_str(), 1);
    else
      unsetenv(name);
  }
  ~Environment() {
    if (before_)
      setenv(name_, before_->c_str(), 1);
    else
      unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> before_;
};

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(GlOptions, PlatformWords) {
  EXPECT_EQ(parseGlPlatform("osmesa"), GlPlatformChoice::Osmesa);
  EXPECT_EQ(parseGlPlatform("egl"), GlPlatformChoice::Egl);
  EXPECT_EQ(parseGlPlatform("auto"), GlPlatformChoice::Auto);
  EXPECT_EQ(messageOf([] { parseGlPlatform("EGL"); }), "expected osmesa, egl or auto, got 'EGL'");
}

TEST(GlOptions, DeviceWords) {
  EXPECT_EQ(parseGlDevice("software"), (GlDevice{GlDevice::Kind::Software, 0}));
  EXPECT_EQ(parseGlDevice("surfaceless"), (GlDevice{GlDevice::Kind::Surfaceless, 0}));
  EXPECT_EQ(parseGlDevice("0"), (GlDevice{GlDevice::Kind::Index, 0}));
  EXPECT_EQ(parseGlDevice("12"), (GlDevice{GlDevice::Kind::Index, 12}));
  for (const char* bad : {"", "-1", "1x", " 1", "gpu", "99999999999"})
    EXPECT_THAT(messageOf([bad] { parseGlDevice(bad); }),
                HasSubstr("expected a device index (0, 1, ...), software or surfaceless"))
        << bad;
  EXPECT_EQ(deviceName(parseGlDevice("3")), "3");
  EXPECT_EQ(deviceName(parseGlDevice("surfaceless")), "surfaceless");
}

TEST(GlOptions, AutoIsOsmesaWhereBuiltInElseEgl) {
  const Environment unset("PHONGDIFF_GL_PLATFORM", std::nullopt);
  const GlTarget t = resolveGlOptions({});
  EXPECT_EQ(t.platform, osmesaBuiltIn() ? GlPlatform::Osmesa : GlPlatform::Egl);
  EXPECT_EQ(t.device, GlDevice{});
  EXPECT_EQ(t.backend, GlBackend::Llvmpipe);
  GlOptions o;
  o.platform = GlPlatformChoice::Auto;
  EXPECT_EQ(resolveGlOptions(o).platform, t.platform);
}

TEST(GlOptions, EnvironmentChoosesWhatTheOptionsLeaveUnset) {
  const Environment platform("PHONGDIFF_GL_PLATFORM", "egl");
  const Environment device("PHONGDIFF_GL_DEVICE", "surfaceless");
  EXPECT_EQ(resolveGlOptions({}).platform, GlPlatform::Egl);
  EXPECT_EQ(resolveGlOptions({}).device.kind, GlDevice::Kind::Surfaceless);
  GlOptions given;
  given.platform = GlPlatformChoice::Egl;
  given.device = GlDevice{GlDevice::Kind::Index, 2};
  EXPECT_EQ(resolveGlOptions(given).device, given.device);  // the options win
}

TEST(GlOptions, BadEnvironmentIsAnInputErrorNamingTheVariable) {
  {
    const Environment platform("PHONGDIFF_GL_PLATFORM", "vulkan");
    EXPECT_EQ(messageOf([] { resolveGlOptions({}); }),
              "PHONGDIFF_GL_PLATFORM: expected osmesa, egl or auto, got 'vulkan'");
  }
  const Environment device("PHONGDIFF_GL_DEVICE", "first");
  EXPECT_THAT(messageOf([] { resolveGlOptions({}); }), HasSubstr("PHONGDIFF_GL_DEVICE: expected"));
}

TEST(GlOptions, AnEglDeviceOnOsmesaIsAnInputError) {
  GlOptions o;
  o.platform = GlPlatformChoice::Osmesa;
  o.device = GlDevice{GlDevice::Kind::Index, 1};
  EXPECT_THAT(messageOf([&o] { resolveGlOptions(o); }),
              HasSubstr("the EGL device 1 was asked for, but the GL platform is osmesa"));
  o.device = GlDevice{};  // OSMesa is a software renderer: fine
  EXPECT_EQ(resolveGlOptions(o).platform, GlPlatform::Osmesa);
}

}  // namespace
}  // namespace phongdiff::gl_reference
