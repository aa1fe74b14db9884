// The GL reference on EGL (docs/gl_reference.md, "Platforms and devices"): Mesa's software
// device, the surfaceless platform, device indices, the backend once per display, faults
// (no libEGL, a device that is not there, no OpenGL 3.3 core), and OSMesa beside EGL in one
// process. Tests that need a GPU skip without one.
#include <cstdlib>
#include <cstring>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "SoftpipeAmbient.hpp"
#include "phongdiff/gl_reference/GlRenderer.hpp"
#include "phongdiff/gl_reference/GlSurvey.hpp"
#include "support/TestScenes.hpp"

namespace phongdiff::gl_reference {
namespace {

using testing::HasSubstr;
using testing::StartsWith;

GlOptions egl(GlDevice device, GlBackend backend = GlBackend::Llvmpipe) {
  GlOptions o;
  o.platform = GlPlatformChoice::Egl;
  o.device = device;
  o.backend = backend;
  return o;
}

const GlDevice kSoftware{GlDevice::Kind::Software, 0};
const GlDevice kSurfaceless{GlDevice::Kind::Surfaceless, 0};

// A red triangle over the centre of a 16 x 16 image, phong-lit.
scene::Scene smallScene() {
  scene::Scene s = test::emptyScene(16, 16);
  test::addTriangles(s, {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}}, glm::dvec3(1, 0.2, 0.1));
  s.lights.push_back({glm::dvec3(1, 2, 4), glm::dvec3(1), std::nullopt});
  return s;
}

core::Image renderOn(GlRenderer& r, const scene::Scene& s) {
  r.prepare(s, {});
  return r.render();
}

bool sameBytes(const core::Image& a, const core::Image& b) {
  return a.rgba.size() == b.rgba.size() &&
         std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(float)) == 0 &&
         a.primitive == b.primitive;
}

std::string glErrorOf(const GlOptions& o) {
  try {
    const GlRenderer r(o);
  } catch (const GlError& e) {
    return e.what();
  }
  return "(no GlError)";
}

int softwareDeviceIndex() {
  for (const GlPlatformSurvey& p : surveyGl(GlBackend::Llvmpipe))
    if (p.platform == GlPlatform::Egl)
      for (const GlDeviceSurvey& d : p.devices)
        if (d.device.kind == GlDevice::Kind::Index &&
            d.detail.find("EGL_MESA_device_software") != std::string::npos)
          return d.device.index;
  return -1;
}

TEST(GlEgl, SoftwareDeviceRunsLlvmpipeAndSaysWhereItRuns) {
  GlRenderer r(egl(kSoftware));
  const GlContextInfo& i = r.info();
  EXPECT_EQ(i.platform, GlPlatform::Egl);
  EXPECT_EQ(i.device, "software");
  EXPECT_THAT(i.deviceDetail, HasSubstr("EGL_MESA_device_software"));
  EXPECT_EQ(i.backend, GlBackend::Llvmpipe);
  EXPECT_THAT(i.renderer, StartsWith("llvmpipe"));
  EXPECT_THAT(i.version, HasSubstr("Core Profile"));
  EXPECT_FALSE(i.vendor.empty());
  EXPECT_EQ(r.description(), i.renderer + " / " + i.version);
  const auto keys = r.provenance();
  ASSERT_GE(keys.size(), 5u);
  EXPECT_EQ(keys[0], (std::pair<std::string, std::string>{"gl_platform", "egl"}));
  EXPECT_EQ(keys[1], (std::pair<std::string, std::string>{"gl_device", "software"}));
  const scene::Scene s = smallScene();
  const core::Image image = renderOn(r, s);
  EXPECT_EQ(test::triangleAt(image, test::pixelOf(s, {0, -0.3, 0})), 0);
  EXPECT_EQ(test::triangleAt(image, {0, 0}), -1);
}

// The surfaceless platform is another display (another gallium screen) of the same
// llvmpipe, and the software device by its index is the same display as by its name.
TEST(GlEgl, SurfacelessAndTheSoftwareDeviceByIndexGiveTheSameBytes) {
  const scene::Scene s = smallScene();
  GlRenderer software(egl(kSoftware));
  GlRenderer surfaceless(egl(kSurfaceless));
  EXPECT_EQ(surfaceless.info().device, "surfaceless");
  EXPECT_THAT(surfaceless.info().renderer, StartsWith("llvmpipe"));
  const core::Image a = renderOn(software, s);
  EXPECT_TRUE(sameBytes(a, renderOn(surfaceless, s)));
  const int index = softwareDeviceIndex();
  ASSERT_GE(index, 0) << "Mesa's EGL lists its software device";
  GlRenderer byIndex(egl({GlDevice::Kind::Index, index}));
  EXPECT_EQ(byIndex.info().device, std::to_string(index));
  EXPECT_TRUE(sameBytes(a, renderOn(byIndex, s)));
}

TEST(GlEgl, DeviceIndexOutOfRangeIsAGlErrorListingTheDevices) {
  EXPECT_THAT(glErrorOf(egl({GlDevice::Kind::Index, 99})),
              HasSubstr("EGL device 99 requested, but EGL lists"));
  EXPECT_THAT(glErrorOf(egl({GlDevice::Kind::Index, 99})), HasSubstr("software device"));
}

// Switching between the platforms in one thread, each context keeps drawing its own
// objects (EGL would otherwise take its context for still current and draw with the other
// platform's context, whose objects have the same names: docs/gl_reference.md).
TEST(GlEgl, OsmesaAndEglTakeTurnsInOneProcess) {
  if (!osmesaBuiltIn()) GTEST_SKIP() << "built without OSMesa";
  GlOptions o;
  o.platform = GlPlatformChoice::Osmesa;
  const scene::Scene red = smallScene();
  scene::Scene green = test::emptyScene(16, 16);
  test::addTriangles(green, {{-2, 0, 0}, {0, -2, 0}, {0, 2, 0}}, glm::dvec3(0.1, 1, 0.2));
  green.lights = red.lights;
  GlRenderer onEgl(egl(kSoftware));
  const core::Image eglGreen = renderOn(onEgl, green);  // objects made in EGL's context
  GlRenderer osmesa(o);
  const core::Image osmesaRed = renderOn(osmesa, red);
  ASSERT_FALSE(sameBytes(eglGreen, osmesaRed));
  for (int turn = 0; turn < 2; ++turn) {
    EXPECT_TRUE(sameBytes(eglGreen, onEgl.render())) << turn;
    EXPECT_TRUE(sameBytes(osmesaRed, osmesa.render())) << turn;
  }
}

// The child's side of the tests below: exit 0 when `check` holds.
[[noreturn]] void exitWith(bool ok, const std::string& why) {
  if (!ok) std::fprintf(stderr, "%s\n", why.c_str());
  std::exit(ok ? 0 : 1);
}

// Mesa reads GALLIUM_DRIVER when an EGL display is initialised: the software device keeps
// its first backend, the surfaceless display can run the other one.
[[noreturn]] void childBackendIsChosenOncePerDisplay() {
  const GlRenderer softpipe(egl(kSoftware, GlBackend::Softpipe));
  const std::string second = glErrorOf(egl(kSoftware, GlBackend::Llvmpipe));
  const GlRenderer llvmpipe(egl(kSurfaceless, GlBackend::Llvmpipe));
  exitWith(softpipe.info().renderer.rfind("softpipe", 0) == 0 &&
               second.find("once per EGL display") != std::string::npos &&
               second.find("separate process") != std::string::npos &&
               llvmpipe.info().renderer.rfind("llvmpipe", 0) == 0,
           softpipe.info().renderer + " | " + second + " | " + llvmpipe.info().renderer);
}

TEST(GlEglDeathTest, BackendIsChosenOncePerDisplay) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(childBackendIsChosenOncePerDisplay(), testing::ExitedWithCode(0), "");
}

// Softpipe through EGL draws what it draws through OSMesa (ids need the pass-through
// geometry stage there too).
[[noreturn]] void childSoftpipeDrawsTheAmbientColourWithIds() {
  GlRenderer r(egl(kSoftware, GlBackend::Softpipe));
  const std::string problem = test::softpipeAmbientProblem(r);
  exitWith(problem.empty(), "on EGL: " + problem);
}

TEST(GlEglDeathTest, SoftpipeDrawsTheAmbientColourWithIds) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(childSoftpipeDrawsTheAmbientColourWithIds(), testing::ExitedWithCode(0), "");
}

// libEGL is opened once per process, on first use: a child that names another library.
[[noreturn]] void childMissingLibEglIsAGlErrorNamingIt() {
  setenv("PHONGDIFF_EGL_LIBRARY", "libEGL-not-installed.so.1", 1);
  const std::string e = glErrorOf(egl(kSoftware));
  exitWith(e.find("cannot load libEGL-not-installed.so.1") != std::string::npos &&
               e.find("libegl1") != std::string::npos,
           e);
}

TEST(GlEglDeathTest, MissingLibEglIsAGlErrorNamingIt) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(childMissingLibEglIsAGlErrorNamingIt(), testing::ExitedWithCode(0), "");
}

// A driver without OpenGL 3.3 core, as Mesa plays one (MESA_GL_VERSION_OVERRIDE, read
// when the display is initialised): the reference refuses it, the survey still reads its
// strings from its default context.
[[noreturn]] void childDeviceWithoutOpenGl33CoreIsRefused() {
  setenv("MESA_GL_VERSION_OVERRIDE", "3.2", 1);
  const std::string e = glErrorOf(egl(kSoftware));
  std::optional<GlDeviceSurvey> software;
  for (const GlPlatformSurvey& p : surveyGl(GlBackend::Llvmpipe))
    if (p.platform == GlPlatform::Egl)
      for (const GlDeviceSurvey& d : p.devices)
        if (d.detail.find("EGL_MESA_device_software") != std::string::npos) software = d;
  exitWith(e.find("cannot make an OpenGL 3.3 core context") != std::string::npos &&
               e.find("EGL_BAD_MATCH") != std::string::npos && software &&
               !software->runsReference && software->version.rfind("3.2", 0) == 0,
           e + " | " + (software ? software->version + " " + software->problem : "none"));
}

TEST(GlEglDeathTest, DeviceWithoutOpenGl33CoreIsRefused) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(childDeviceWithoutOpenGl33CoreIsRefused(), testing::ExitedWithCode(0), "");
}

TEST(GlSurvey, ListsBothPlatformsAndTheSoftwareDevice) {
  const std::vector<GlPlatformSurvey> all = surveyGl(GlBackend::Llvmpipe);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].platform, GlPlatform::Osmesa);
  EXPECT_EQ(all[0].builtIn, osmesaBuiltIn());
  EXPECT_EQ(!all[0].devices.empty() && all[0].devices[0].runsReference, osmesaBuiltIn());
  const GlPlatformSurvey& e = all[1];
  EXPECT_EQ(e.platform, GlPlatform::Egl);
  EXPECT_EQ(e.problem, "");
  EXPECT_THAT(e.extensions, HasSubstr("EGL_EXT_device_enumeration"));
  bool software = false, surfaceless = false;
  for (const GlDeviceSurvey& d : e.devices) {
    if (d.detail.find("EGL_MESA_device_software") != std::string::npos) {
      software = true;
      EXPECT_TRUE(d.runsReference) << d.problem;
      EXPECT_THAT(d.renderer, StartsWith("llvmpipe"));
      EXPECT_FALSE(d.vendor.empty());
    }
    surfaceless = surfaceless || d.device.kind == GlDevice::Kind::Surfaceless;
  }
  EXPECT_TRUE(software);
  EXPECT_TRUE(surfaceless);
}

// A GPU (an EGL device that is not Mesa's software one) runs the reference on its own
// driver: no backend, and a red triangle's pixels carry its id.
TEST(GlGpu, AGpuDeviceRunsTheReference) {
  std::optional<GlDeviceSurvey> gpu;
  for (const GlPlatformSurvey& p : surveyGl(GlBackend::Llvmpipe))
    if (p.platform == GlPlatform::Egl)
      for (const GlDeviceSurvey& d : p.devices)
        if (d.device.kind == GlDevice::Kind::Index &&
            d.detail.find("EGL_MESA_device_software") == std::string::npos && !gpu)
          gpu = d;
  if (!gpu) GTEST_SKIP() << "no GPU: EGL lists only Mesa's software device";
  if (!gpu->runsReference) GTEST_SKIP() << "the GPU cannot run the reference: " << gpu->problem;
  GlRenderer r(egl(gpu->device));
  EXPECT_FALSE(r.info().backend.has_value());
  EXPECT_THAT(glErrorOf(egl(gpu->device, GlBackend::Softpipe)), HasSubstr("a GPU"));
  const scene::Scene s = smallScene();
  const core::Image image = renderOn(r, s);
  EXPECT_EQ(test::triangleAt(image, test::pixelOf(s, {0, -0.3, 0})), 0);
  EXPECT_EQ(test::triangleAt(image, {0, 0}), -1);
}

}  // namespace
}  // namespace phongdiff::gl_reference
