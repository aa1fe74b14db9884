// The AVX2 visibility pass against the scalar reference, and both against the definition
// (covers() and the depth formula, pixel by pixel): identical depth bits and winners on
// the set-up triangles of every bundled scene (and h3 when present), on random triangles
// of every awkward kind, in both visibility modes; the int32 bound of the fast paths holds
// and is tight enough to be used on both sides of it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "Clipper.hpp"
#include "TestScenes.hpp"
#include "TileRasterizer.hpp"
#include "phongdiff/scene/SceneLoader.hpp"
#include "phongdiff/software/SimdKernel.hpp"

namespace phongdiff::software {
namespace {

// A framebuffer drawn band by band; each band in its own allocation followed by guard
// cells, so that a write past a band's end shows.
struct Frame {
  static constexpr int kGuard = 16;
  static constexpr float kGuardDepth = -7.0f;
  static constexpr std::int32_t kGuardWinner = -7;
  int width = 0, height = 0;
  std::vector<float> depth;  // width * height
  std::vector<std::int32_t> winner;
  bool guardsIntact = true;
};

enum class Kernel { Scalar, Avx2, Definition };

// The definition: every pixel of the box in list order, covers() and the documented depth.
void drawByDefinition(std::span<const RasterTriangle> tris, std::span<const std::uint32_t> list,
                      bool depthTest, const BandTarget& b) {
  for (const std::uint32_t i : list) {
    const RasterTriangle& t = tris[i];
    for (int py = std::max(t.minY, b.y0); py <= std::min(t.maxY, b.y1 - 1); ++py)
      for (int px = t.minX; px <= t.maxX; ++px) {
        if (!covers(t, px, py)) continue;
        const float z = std::clamp(planeDepth(t, px, py), 0.0f, 1.0f);
        const std::size_t k = static_cast<std::size_t>(py - b.y0) * b.width + px;
        if (depthTest && !(z < b.depth[k])) continue;
        b.depth[k] = z;
        b.winner[k] = static_cast<std::int32_t>(i);
      }
  }
}

Frame draw(Kernel kernel, const std::vector<RasterTriangle>& tris, int width, int height,
           int bandRows, bool depthTest) {
  Frame f;
  f.width = width;
  f.height = height;
  for (int y0 = 0; y0 < height; y0 += bandRows) {
    const int y1 = std::min(y0 + bandRows, height);
    std::vector<std::uint32_t> list;
    for (std::uint32_t i = 0; i < tris.size(); ++i)
      if (tris[i].minY < y1 && tris[i].maxY >= y0) list.push_back(i);
    const std::size_t n = static_cast<std::size_t>(y1 - y0) * width;
    std::vector<float> depth(n + Frame::kGuard, Frame::kGuardDepth);
    std::vector<std::int32_t> winner(n + Frame::kGuard, Frame::kGuardWinner);
    const BandTarget b{width, y0, y1, depth.data(), winner.data()};
    TileRasterizer::clear(b);
    if (kernel == Kernel::Definition) {
      drawByDefinition(tris, list, depthTest, b);
    } else {
      // The band's triangles in list order, each with its index as id.
      std::vector<RasterTriangle> band;
      std::vector<std::int32_t> ids;
      for (const std::uint32_t i : list) {
        band.push_back(tris[i]);
        ids.push_back(static_cast<std::int32_t>(i));
      }
      if (kernel == Kernel::Scalar)
        TileRasterizer::rasterize<SimdKernel::Scalar>(band, ids, depthTest, b);
      else
        TileRasterizer::rasterize<SimdKernel::Avx2>(band, ids, depthTest, b);
    }
    for (std::size_t k = n; k < depth.size(); ++k)
      f.guardsIntact =
          f.guardsIntact && depth[k] == Frame::kGuardDepth && winner[k] == Frame::kGuardWinner;
    f.depth.insert(f.depth.end(), depth.begin(), depth.begin() + static_cast<std::ptrdiff_t>(n));
    f.winner.insert(f.winner.end(), winner.begin(),
                    winner.begin() + static_cast<std::ptrdiff_t>(n));
  }
  return f;
}

// Pixels whose depth bits or winner differ.
long differing(const Frame& a, const Frame& b) {
  long n = 0;
  for (std::size_t i = 0; i < a.depth.size(); ++i)
    n += std::memcmp(&a.depth[i], &b.depth[i], sizeof(float)) != 0 || a.winner[i] != b.winner[i];
  return n;
}

long drawn(const Frame& f) {
  return static_cast<long>(
      std::count_if(f.winner.begin(), f.winner.end(), [](std::int32_t w) { return w >= 0; }));
}

// Both kernels and the definition, both visibility modes, bands of 16 rows (half the
// pipeline's) and, with oddBands, of 7 too.
void expectSameEverywhere(const std::vector<RasterTriangle>& tris, int width, int height,
                          const std::string& what, bool oddBands = false) {
  for (const bool depthTest : {true, false})
    for (const int bandRows : {16, 7}) {
      if (bandRows == 7 && !oddBands) continue;
      const Frame reference = draw(Kernel::Definition, tris, width, height, bandRows, depthTest);
      const Frame scalar = draw(Kernel::Scalar, tris, width, height, bandRows, depthTest);
      EXPECT_EQ(differing(reference, scalar), 0)
          << what << ": scalar, depth test " << depthTest << ", bands of " << bandRows;
      EXPECT_TRUE(scalar.guardsIntact) << what;
      if (!avx2Supported()) continue;
      const Frame avx2 = draw(Kernel::Avx2, tris, width, height, bandRows, depthTest);
      EXPECT_EQ(differing(reference, avx2), 0)
          << what << ": AVX2, depth test " << depthTest << ", bands of " << bandRows;
      EXPECT_TRUE(avx2.guardsIntact) << what;
    }
}

bool setup(float ax, float ay, float bx, float by, float cx, float cy, std::array<float, 3> z,
           int width, int height, RasterTriangle& t) {
  std::array<int, 3> order;
  return setupTriangle({WindowVertex{ax, ay, z[0]}, {bx, by, z[1]}, {cx, cy, z[2]}}, width, height,
                       t, order);
}

// The triangles of a scene that need no clipping, set up as the pipeline sets them up.
std::vector<RasterTriangle> sceneTriangles(const scene::Scene& s) {
  std::vector<RasterTriangle> out;
  const glm::mat4 mvp(s.camera.projection() * s.camera.view());
  for (const scene::Object& o : s.objects)
    for (const glm::uvec3& tri : o.mesh.triangles) {
      std::array<WindowVertex, 3> w;
      bool inside = true;
      for (int k = 0; k < 3; ++k) {
        const glm::vec4 clip = mvp * glm::vec4(glm::vec3(o.mesh.positions[tri[k]]), 1.0f);
        inside = inside && clip.w > 0.0f && outcode(clip) == 0;
        w[static_cast<std::size_t>(k)] =
            windowVertex(clip, s.image.width, s.image.height, ViewportRounding::VertexStage);
      }
      RasterTriangle t;
      std::array<int, 3> order;
      if (inside && setupTriangle(w, s.image.width, s.image.height, t, order)) out.push_back(t);
    }
  return out;
}

bool isScene(const std::filesystem::path& path) {
  if (path.extension() != ".json") return false;
  std::ifstream in(path);
  return nlohmann::json::parse(in).contains("camera");
}

std::size_t triangleCount(const scene::Scene& s) {
  std::size_t n = 0;
  for (const scene::Object& o : s.objects) n += o.mesh.triangles.size();
  return n;
}

// The whole renderer (clipping included) through both kernels: same ids, same colour bits.
void expectSameRender(const scene::Scene& s, const std::string& name) {
  for (const scene::Visibility v : {scene::Visibility::ZBuffer, scene::Visibility::Painter}) {
    scene::RenderOptions o;
    o.shading = scene::Shading::Flat;  // the winners are what is compared
    o.visibility = v;
    o.threads = 2;
    SoftwareRenderer scalarRenderer(Precision::Float, SimdKernel::Scalar);
    scalarRenderer.prepare(s, o);
    const core::Image scalar = scalarRenderer.render();
    SoftwareRenderer avx2Renderer(Precision::Float, SimdKernel::Avx2);
    avx2Renderer.prepare(s, o);
    const core::Image avx2 = avx2Renderer.render();
    EXPECT_EQ(scalar.primitive, avx2.primitive) << name << " visibility " << int(v);
    EXPECT_EQ(std::memcmp(scalar.rgba.data(), avx2.rgba.data(), scalar.rgba.size() * sizeof(float)),
              0)
        << name << " visibility " << int(v);
  }
}

TEST(RasterKernel, SameDepthAndWinnersOnEveryBundledScene) {
  if (!avx2Supported()) GTEST_SKIP() << "no AVX2 on this CPU";
  int scenes = 0;
  for (const char* dir : {"/data/scenes", "/data/hard"})
    for (const auto& entry :
         std::filesystem::directory_iterator(PHONGDIFF_SOURCE_DIR + std::string(dir))) {
      // subpixel.json: 2M triangles, whose loading alone takes longer than the rest; its
      // sub-pixel triangles are in the random set too.
      if (!isScene(entry.path()) || entry.path().filename() == "subpixel.json") continue;
      const scene::Scene s = scene::loadScene(entry.path().string());
      if (triangleCount(s) > 1'000'000) continue;  // for time
      const std::string name = entry.path().filename().string();
      const std::vector<RasterTriangle> tris = sceneTriangles(s);
      if (!tris.empty()) expectSameEverywhere(tris, s.image.width, s.image.height, name);
      expectSameRender(s, name);
      ++scenes;
    }
  EXPECT_GT(scenes, 15);
}

TEST(RasterKernel, SameDepthAndWinnersOnTheCourseScene) {
  if (!avx2Supported()) GTEST_SKIP() << "no AVX2 on this CPU";
  const std::filesystem::path h3 = PHONGDIFF_SHARED_DATA "/h3/scene.json";
  if (!std::filesystem::exists(h3)) GTEST_SKIP() << "no course scene";
  const scene::Scene s = scene::loadScene(h3.string());
  const std::vector<RasterTriangle> tris = sceneTriangles(s);
  EXPECT_GT(tris.size(), 9000u);
  expectSameEverywhere(tris, s.image.width, s.image.height, "h3");
  expectSameRender(s, "h3");
}

// Random triangles of every kind the fast paths must get right, depths beyond [0, 1]
// (clamped), shared depths (ties keep the first), and planes whose depth overflows to
// inf or NaN (NaN never passes LESS; painter writes it).
TEST(RasterKernel, SameDepthAndWinnersOnRandomTriangles) {
  constexpr int kWidth = 203, kHeight = 157;  // rows not a multiple of 8 lanes
  std::mt19937 rng(20261215);
  auto uniform = [&](float lo, float hi) {
    return std::uniform_real_distribution<float>(lo, hi)(rng);
  };
  std::vector<RasterTriangle> tris;
  while (tris.size() < 2500) {
    const int kind = static_cast<int>(tris.size() % 8);
    const float cx = uniform(-20.0f, kWidth + 20.0f), cy = uniform(-20.0f, kHeight + 20.0f);
    // Extent of the vertices around (cx, cy) per kind: small as in h3, medium, straddling
    // the int32 bound (about 128 px), huge (int64 everywhere), sub-pixel, sliver, far,
    // and a needle: at most 6 px wide but 10^5 px tall, a narrow box beyond int32.
    const float extent[8] = {4.0f, 30.0f, 128.0f, 3000.0f, 0.7f, 90.0f, 1.0e6f, 1.0e5f};
    const float r = extent[kind];
    float v[6];
    for (float& c : v) c = uniform(-r, r);
    if (kind == 5) {  // sliver: the third vertex near the line of the first two
      const float s = uniform(0.0f, 1.0f);
      v[4] = v[0] + s * (v[2] - v[0]) + uniform(-0.3f, 0.3f);
      v[5] = v[1] + s * (v[3] - v[1]) + uniform(-0.3f, 0.3f);
    }
    if (kind == 7)
      for (int k = 0; k < 6; k += 2) v[k] = uniform(-3.0f, 3.0f);
    const std::array<float, 3> z{uniform(-0.2f, 1.2f), uniform(-0.2f, 1.2f), uniform(-0.2f, 1.2f)};
    RasterTriangle t;
    if (!setup(cx + v[0], cy + v[1], cx + v[2], cy + v[3], cx + v[4], cy + v[5], z, kWidth, kHeight,
               t))
      continue;
    if (tris.size() % 11 == 10) {  // the depth of an earlier triangle: ties
      const std::size_t j = tris.size() / 2;
      t.z0 = tris[j].z0;
      t.dzdx = tris[j].dzdx;
      t.dzdy = tris[j].dzdy;
    }
    EXPECT_EQ(t.int32Edges, edgeValuesFitInt32(t));
    if (tris.size() % 13 == 12) t.int32Edges = false;  // int64 is always allowed
    if (tris.size() % 37 == 36) {  // z0 + dzdx px overflows; with dzdy of the other sign, NaN
      t.dzdx = 3.0e38f;
      t.dzdy = tris.size() % 74 == 73 ? -3.0e38f : 0.0f;
    }
    tris.push_back(t);
  }
  int fits = 0;
  for (const RasterTriangle& t : tris) fits += t.int32Edges ? 1 : 0;
  EXPECT_GT(fits, 1000);  // both sides of the bound are exercised
  EXPECT_GT(static_cast<int>(tris.size()) - fits, 500);
  expectSameEverywhere(tris, kWidth, kHeight, "random", true);
  EXPECT_GT(drawn(draw(Kernel::Definition, tris, kWidth, kHeight, 16, false)),
            kWidth * kHeight / 2);
}

// The stated bound: where edgeValuesFitInt32, the biased values at every sample a kernel
// steps through (the box and one past its last row and column) are in int32. A linear
// function's extremes over a rectangle are at its corners.
TEST(RasterKernel, Int32BoundHoldsOverTheSteppedBox) {
  constexpr int kSize = 400;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> pos(-50.0f, kSize + 50.0f), size(100.0f, 200.0f);
  int checked = 0;
  for (int n = 0; n < 20000; ++n) {
    const float x = pos(rng), y = pos(rng), w = size(rng), h = size(rng);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    RasterTriangle t;
    if (!setup(x, y, x + w * u(rng), y + h, x + w, y + h * u(rng), {0.5f, 0.5f, 0.5f}, kSize, kSize,
               t) ||
        !edgeValuesFitInt32(t))
      continue;
    ++checked;
    for (const EdgePlane& e : t.edge)
      for (const int px : {t.minX, t.maxX + 1})
        for (const int py : {t.minY, t.maxY + 1}) {
          const std::int64_t v = edgeValue(e, px, py) + e.bias - 1;
          ASSERT_GE(v, std::numeric_limits<std::int32_t>::min());
          ASSERT_LE(v, std::numeric_limits<std::int32_t>::max());
        }
  }
  EXPECT_GT(checked, 1000);
}

// Right triangles whose vertex box makes B = 2XY + 256 (X + Y) just below and just above
// INT32_MAX (X = Y = 32640 and 32641 in 1/256 px, about 127.5 px), the right angle at
// each corner of the box: one side takes the int32 paths, the other int64; both draw as
// the definition does.
TEST(RasterKernel, TrianglesJustInsideAndJustOutsideTheInt32Bound) {
  auto bound = [](std::int64_t x) { return 2 * x * x + 256 * (x + x); };
  ASSERT_LE(bound(32640), std::numeric_limits<std::int32_t>::max());
  ASSERT_GT(bound(32641), std::numeric_limits<std::int32_t>::max());
  constexpr int kSize = 160;
  for (const std::int64_t extent : {32640, 32641}) {
    std::vector<RasterTriangle> tris;
    // Fixed X = (x - 0.5) 256: vertex positions in pixels that snap exactly.
    const float d = static_cast<float>(extent) / 256.0f, o = 10.5f;
    const float corners[4][6] = {{o, o, o + d, o, o, o + d},
                                 {o + d, o, o + d, o + d, o, o},
                                 {o + d, o + d, o, o + d, o + d, o},
                                 {o, o + d, o, o, o + d, o + d}};
    for (const auto& c : corners) {
      RasterTriangle t;
      ASSERT_TRUE(setup(c[0], c[1], c[2], c[3], c[4], c[5], {0.2f, 0.5f, 0.8f}, kSize, kSize, t));
      EXPECT_EQ(edgeValuesFitInt32(t), extent == 32640);
      tris.push_back(t);
    }
    expectSameEverywhere(tris, kSize, kSize, "extent " + std::to_string(extent), true);
    // Each triangle covers about 127.5^2 / 2 pixels; the four together the whole box.
    EXPECT_GT(drawn(draw(Kernel::Definition, tris, kSize, kSize, 16, true)), 127 * 127);
  }
}

}  // namespace
}  // namespace phongdiff::software
