// The kernel a renderer is given is the one that runs. The two kernels give the same bits
// (SimdKernelTest), so no image can tell them apart: this binary is linked with
// `--wrap` on each eight-lane kernel the pipeline calls (tests/software/CMakeLists.txt),
// so that every call of one is counted here before it runs. With the scalar choice no
// lane kernel may run at all, in any stage, shading, visibility or precision, in
// render, explain or StageTimer; with the AVX2 choice each of them runs on these scenes,
// which shows that the counting sees them. Its own binary: the wrapping is the link's.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <span>
#include <string>

#include "BandShader.hpp"
#include "BandSpansAvx2.hpp"
#include "PlaneSetupAvx2.hpp"
#include "TestScenes.hpp"
#include "TileRasterizerAvx2.hpp"
#include "TriangleSetupAvx2.hpp"
#include "phongdiff/scene/SceneLoader.hpp"
#include "phongdiff/software/SimdKernel.hpp"
#include "phongdiff/software/StageTimer.hpp"

namespace {

using namespace phongdiff;
using namespace phongdiff::software;

enum Lane {
  kTransform,
  kLighting,
  kBandSpans,
  kBlockBands,
  kBandMask,
  kPackWindows,
  kSetup,
  kDrawSmall,
  kRasterize,
  kListWinners,
  kPackPlanes,
  kPlanes,
  kShadePhong,
  kShadeGouraud,
  kLaneCount
};
constexpr std::array<const char*, kLaneCount> kLaneNames{
    "transformVerticesAvx2", "lightVerticesAvx2",      "bandSpansAvx2",
    "blockBandsAvx2",        "bandMaskAvx2",           "packWindows8Avx2",
    "setupTriangles8Avx2",   "drawSmallTrianglesAvx2", "rasterizeAvx2",
    "listWinnersAvx2",       "packPlaneInputs8Avx2",   "planes8Avx2",
    "shadePhongRowsAvx2",    "shadeGouraudRowsAvx2"};

std::array<std::atomic<long>, kLaneCount> gCalls{};

std::array<long, kLaneCount> callsSoFar() {
  std::array<long, kLaneCount> n{};
  for (std::size_t i = 0; i < n.size(); ++i) n[i] = gCalls[i].load();
  return n;
}

}  // namespace

// __wrap_X is what the pipeline's calls of X (a mangled name) reach; __real_X is X itself.
#define COUNTED_LANE(lane, mangled, ret, params, args)    \
  extern "C" ret __real_##mangled params;                 \
  extern "C" ret __wrap_##mangled params {                \
    gCalls[lane].fetch_add(1, std::memory_order_relaxed); \
    return __real_##mangled args;                         \
  }

// NOLINTBEGIN(bugprone-reserved-identifier): the names --wrap gives.
COUNTED_LANE(
    kTransform,
    _ZN9phongdiff8software21transformVerticesAvx2ERKN3glm3matILi4ELi4EfLNS1_9qualifierE0EEEPKNS1_3vecILi3EfLS3_0EEEmiijPNS0_12ScreenVertexIfEEPjPi,
    void,
    (const glm::mat4& mvp, const glm::vec3* positions, std::size_t count, int width, int height,
     std::uint32_t notFinite, ScreenVertex<float>* screen, std::uint32_t* code,
     std::int32_t* fixedY),
    (mvp, positions, count, width, height, notFinite, screen, code, fixedY))
COUNTED_LANE(
    kLighting,
    _ZN9phongdiff8software17lightVerticesAvx2ERKNS_5scene10PhongTermsIfEEPKN3glm3vecILi3EfLNS6_9qualifierE0EEESB_SB_RSA_mPS9_,
    void,
    (const scene::PhongTerms<float>& terms, const glm::vec3* positions, const glm::vec3* normals,
     const glm::vec3* colours, const glm::vec3& eye, std::size_t count, glm::vec3* lit),
    (terms, positions, normals, colours, eye, count, lit))
COUNTED_LANE(kBandSpans, _ZN9phongdiff8software13bandSpansAvx2ERKNS0_13BandSpanInputEPjS4_,
             std::size_t, (const BandSpanInput& in, std::uint32_t* span, std::uint32_t* needScalar),
             (in, span, needScalar))
COUNTED_LANE(kBlockBands, _ZN9phongdiff8software14blockBandsAvx2EPKjmPi, void,
             (const std::uint32_t* span, std::size_t count, int* range), (span, count, range))
COUNTED_LANE(kBandMask, _ZN9phongdiff8software12bandMaskAvx2EPKjmiPm, std::uint64_t,
             (const std::uint32_t* span, std::size_t count, int band, std::uint64_t* flagged),
             (span, count, band, flagged))
COUNTED_LANE(
    kPackWindows,
    _ZN9phongdiff8software16packWindows8Avx2ERA3_A8_KPKNS0_12WindowVertexERNS0_16WindowTriangles8E,
    void, (const WindowVertex* const (&v)[3][8], WindowTriangles8& out), (v, out))
COUNTED_LANE(
    kSetup,
    _ZN9phongdiff8software19setupTriangles8Avx2ERKNS0_16WindowTriangles8EiiiPNS0_14RasterTriangleEPjiiRNS0_15SmallTriangles8E,
    unsigned,
    (const WindowTriangles8& in, int count, int width, int height, RasterTriangle* out,
     unsigned* swapped, int y0, int y1, SmallTriangles8& small),
    (in, count, width, height, out, swapped, y0, y1, small))
COUNTED_LANE(
    kDrawSmall,
    _ZN9phongdiff8software22drawSmallTrianglesAvx2ERKNS0_15SmallTriangles8EjRA8_KibRKNS0_10BandTargetE,
    void,
    (const SmallTriangles8& small, unsigned lanes, const std::int32_t (&local)[8], bool depthTest,
     const BandTarget& target),
    (small, lanes, local, depthTest, target))
COUNTED_LANE(
    kRasterize,
    _ZN9phongdiff8software13rasterizeAvx2ESt4spanIKNS0_14RasterTriangleELm18446744073709551615EES1_IKiLm18446744073709551615EEbRKNS0_10BandTargetE,
    void,
    (std::span<const RasterTriangle> tris, std::span<const std::int32_t> ids, bool depthTest,
     const BandTarget& target),
    (tris, ids, depthTest, target))
COUNTED_LANE(kListWinners, _ZN9phongdiff8software15listWinnersAvx2EPimS1_PKiS1_m, std::size_t,
             (std::int32_t * winner, std::size_t pixels, std::int32_t* slot,
              const std::int32_t* ids, std::int32_t* list, std::size_t listed),
             (winner, pixels, slot, ids, list, listed))
COUNTED_LANE(
    kPackPlanes,
    _ZN9phongdiff8software20packPlaneInputs8Avx2ERA3_A8_KPKNS0_12ScreenVertexIfEERA3_A3_A8_KPKN3glm3vecILi3EfLNS9_9qualifierE0EEEiibRNS0_12PlaneInputs8E,
    void,
    (const ScreenVertex<float>* const (&screen)[3][8],
     const scene::Vec3<float>* const (&attr)[3][3][8], int count, int varyings, bool perspective,
     PlaneInputs8& out),
    (screen, attr, count, varyings, perspective, out))
COUNTED_LANE(kPlanes,
             _ZN9phongdiff8software11planes8Avx2ERKNS0_12PlaneInputs8EiibPNS0_13ShadeTriangleIfEE,
             void,
             (const PlaneInputs8& in, int count, int varyings, bool relative,
              ShadeTriangle<float>* out),
             (in, count, varyings, relative, out))
COUNTED_LANE(
    kShadePhong,
    _ZN9phongdiff8software18shadePhongRowsAvx2ERKNS0_11ShadeInputsIfEENS_5scene13InterpolationEiiPKiRNS_4core5ImageE,
    void,
    (const ShadeInputs<float>& in, scene::Interpolation interpolation, int y0, int y1,
     const std::int32_t* winner, core::Image& image),
    (in, interpolation, y0, y1, winner, image))
COUNTED_LANE(
    kShadeGouraud,
    _ZN9phongdiff8software20shadeGouraudRowsAvx2ERKNS0_11ShadeInputsIfEENS_5scene13InterpolationEiiPKiRNS_4core5ImageE,
    void,
    (const ShadeInputs<float>& in, scene::Interpolation interpolation, int y0, int y1,
     const std::int32_t* winner, core::Image& image),
    (in, interpolation, y0, y1, winner, image))
// NOLINTEND(bugprone-reserved-identifier)

namespace {

// The default scene (large triangles, some clipped) and a fine sphere (small ones)
// before a large quad.
std::array<scene::Scene, 2> scenes() {
  scene::Scene sphere = test::makeScene(160, 120);
  sphere.lights.push_back({{2, 3, 0}, {1, 1, 1}, std::nullopt});
  scene::Material m;
  test::addSphere(sphere, {0, 0, -3}, 1.2, 48, 96, m);
  test::addObject(sphere, {{-4, -4, -6}, {4, -4, -6}, {4, 4, -6}, {-4, 4, -6}},
                  {{0, 1, 2}, {0, 2, 3}}, {}, m);
  return {scene::defaultScene(), sphere};
}

// Every shading, visibility, precision and both plane kinds, rendered, explained at one
// pixel and run stage by stage.
void runEverything(SimdKernel kernel) {
  for (const scene::Scene& s : scenes())
    for (const scene::Shading shading :
         {scene::Shading::Phong, scene::Shading::Gouraud, scene::Shading::Flat})
      for (const scene::Visibility visibility :
           {scene::Visibility::ZBuffer, scene::Visibility::Painter})
        for (const Precision precision : {Precision::Float, Precision::Double})
          for (const scene::Planes planes : {scene::Planes::Llvmpipe, scene::Planes::Precise}) {
            scene::RenderOptions o;
            o.shading = shading;
            o.visibility = visibility;
            o.planes = planes;
            o.threads = 2;
            SoftwareRenderer r(precision, kernel);
            r.prepare(s, o);
            const core::Image image = r.render();
            (void)r.explain(image.width / 2, image.height / 2);
            StageTimer timer(s, o, precision, kernel);
            for (const Stage stage :
                 {Stage::Vertices, Stage::Binning, Stage::Rasterization, Stage::Bands})
              (void)timer.run(stage);
          }
}

TEST(KernelChoice, ScalarRunsNoLaneKernel) {
  const std::array<long, kLaneCount> before = callsSoFar();
  runEverything(SimdKernel::Scalar);
  const std::array<long, kLaneCount> after = callsSoFar();
  for (std::size_t i = 0; i < after.size(); ++i)
    EXPECT_EQ(after[i] - before[i], 0) << kLaneNames[i];
}

TEST(KernelChoice, Avx2RunsEveryLaneKernel) {
  if (!avx2Supported()) GTEST_SKIP() << "no AVX2 on this CPU";
  const std::array<long, kLaneCount> before = callsSoFar();
  runEverything(SimdKernel::Avx2);
  const std::array<long, kLaneCount> after = callsSoFar();
  for (std::size_t i = 0; i < after.size(); ++i)
    EXPECT_GT(after[i] - before[i], 0) << kLaneNames[i];
}

// A renderer given no kernel runs what PHONGDIFF_SHADING_KERNEL says (CTest runs this once
// with it set to "scalar", once without).
TEST(KernelChoice, DefaultFollowsTheEnvironment) {
  const char* env = std::getenv("PHONGDIFF_SHADING_KERNEL");
  const bool scalar = env != nullptr && std::strcmp(env, "scalar") == 0;
  if (!scalar && !avx2Supported()) GTEST_SKIP() << "no AVX2 on this CPU";
  const std::array<long, kLaneCount> before = callsSoFar();
  for (const scene::Scene& s : scenes()) {
    SoftwareRenderer r;
    r.prepare(s, {});
    (void)r.render();
  }
  const std::array<long, kLaneCount> after = callsSoFar();
  long calls = 0;
  for (std::size_t i = 0; i < after.size(); ++i) calls += after[i] - before[i];
  if (scalar)
    EXPECT_EQ(calls, 0);
  else
    EXPECT_GT(calls, 0);
}

}  // namespace
