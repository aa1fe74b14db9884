// Per-stage benchmarks of the software pipeline (docs/performance.md): vertex transform, triangle
// setup, binning, rasterization (visibility) and shading, each timed alone on data prepared once
// from a scene through the stages' public headers. The uv sphere of 1M triangles at 1920x1080 and,
// when present, the course scene h3. Not run by ctest:
//   build/bench/stage_bench [--benchmark_filter=Shade]
// The binning here is the simplest form of Pipeline::bin (private there), over one array
// rather than per 1024-triangle chunk.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <random>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "TriangleSetupAvx2.hpp"  // private to the library: the include path names software/src
#include "VertexTransform.hpp"
#include "phongdiff/scene/PhongModel.hpp"
#include "phongdiff/scene/SceneLoader.hpp"
#include "phongdiff/software/BandShader.hpp"
#include "phongdiff/software/FillConvention.hpp"
#include "phongdiff/software/Pipeline.hpp"
#include "phongdiff/software/PlaneSetup.hpp"
#include "phongdiff/software/ShadingKernel.hpp"
#include "phongdiff/software/TileRasterizer.hpp"
#include "phongdiff/software/TriangleSetup.hpp"

namespace {

using namespace phongdiff;
using software::RasterTriangle;
using software::ShadeTriangle;

// One scene's stage inputs: window vertices per triangle, then each stage's output.
struct StageData {
  scene::Scene scene;
  std::vector<std::array<software::WindowVertex, 3>> windows;
  std::vector<std::array<glm::vec4, 3>> clips;                          // for the planes' 1/w
  std::vector<std::array<std::array<scene::Vec3<float>, 3>, 3>> attrs;  // [vertex][slot]
  std::vector<RasterTriangle> raster;
  std::vector<ShadeTriangle<float>> shade;
  std::vector<std::vector<RasterTriangle>> bins;
  std::vector<std::vector<std::int32_t>> binIds;
  std::vector<float> depth;
  std::vector<std::int32_t> winner;
  std::vector<scene::PhongTerms<float>> terms;
  int width = 0, height = 0;
};

// Each band's triangles copied in draw order with their ids, as the pipeline's band
// task hands them to the rasterizer.
void bin(StageData& d) {
  for (auto& b : d.bins) b.clear();
  for (auto& b : d.binIds) b.clear();
  for (std::uint32_t i = 0; i < d.raster.size(); ++i)
    for (int band = d.raster[i].minY / software::kBandRows;
         band <= d.raster[i].maxY / software::kBandRows; ++band) {
      d.bins[static_cast<std::size_t>(band)].push_back(d.raster[i]);
      d.binIds[static_cast<std::size_t>(band)].push_back(static_cast<std::int32_t>(i));
    }
}

// Setup of every triangle: snapped edges (setupTriangle) and the perspective planes of
// position, normal and colour, as the pipeline's planes() builds them.
void setup(StageData& d) {
  d.raster.clear();
  d.shade.clear();
  const float hw = 0.5f * float(d.width), hh = 0.5f * float(d.height);
  for (std::size_t t = 0; t < d.windows.size(); ++t) {
    RasterTriangle r;
    std::array<int, 3> order;
    if (!software::setupTriangle(d.windows[t], d.width, d.height, r, order)) continue;
    std::array<float, 3> x, y, oow;
    for (int k = 0; k < 3; ++k) {
      const glm::vec4& p = d.clips[t][static_cast<std::size_t>(order[k])];
      const float iw = 1.0f / p.w;
      x[k] = p.x * iw * hw + hw;
      y[k] = p.y * iw * (software::kFramebufferYZeroTop ? -hh : hh) + hh;
      oow[k] = iw;
    }
    const software::PlaneSetup<float> planes(x, y);
    ShadeTriangle<float> s{};
    s.oow = planes(oow[0], oow[1], oow[2]);
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) {
        std::array<float, 3> v;
        for (int k = 0; k < 3; ++k)
          v[k] = d.attrs[t][static_cast<std::size_t>(order[k])][a][c] * oow[k];
        s.attr[a][c] = planes(v[0], v[1], v[2]);
      }
    s.object = 0;
    s.primitive = static_cast<std::int32_t>(t);
    d.raster.push_back(r);
    d.shade.push_back(s);
  }
}

void rasterize(StageData& d) {
  for (std::size_t band = 0; band < d.bins.size(); ++band) {
    const int y0 = static_cast<int>(band) * software::kBandRows;
    const int y1 = std::min(y0 + software::kBandRows, d.height);
    const std::size_t offset = static_cast<std::size_t>(y0) * d.width;
    const software::BandTarget target{d.width, y0, y1, d.depth.data() + offset,
                                      d.winner.data() + offset};
    software::TileRasterizer::clear(target);
    software::TileRasterizer::rasterize(d.bins[band], d.binIds[band], true, target);
  }
}

void shade(StageData& d, core::Image& image) {
  // One array read in the shading pass's blocks: block c's first triangle is c << kChunkIdBits.
  std::vector<const ShadeTriangle<float>*> chunks;
  for (std::size_t i = 0; i < d.shade.size(); i += std::size_t{1} << software::kChunkIdBits)
    chunks.push_back(d.shade.data() + i);
  const software::ShadeInputs<float> in{{chunks},
                                        &d.terms,
                                        scene::Vec3<float>(d.scene.camera.eye),
                                        glm::vec3(d.scene.image.background)};
  for (std::size_t band = 0; band < d.bins.size(); ++band) {
    const int y0 = static_cast<int>(band) * software::kBandRows;
    const int y1 = std::min(y0 + software::kBandRows, d.height);
    software::BandShader<float>::shade(
        in, scene::Shading::Phong, scene::Interpolation::Perspective, y0, y1,
        d.winner.data() + static_cast<std::size_t>(y0) * d.width, image);
  }
}

// The first object only (both scenes have one), world coordinates, triangles wholly in
// front of the camera (no clipping: that is not a stage measured here).
std::unique_ptr<StageData> prepare(scene::Scene s) {
  auto d = std::make_unique<StageData>();
  d->width = s.image.width;
  d->height = s.image.height;
  const glm::mat4 mvp(s.camera.projection() * s.camera.view());
  const scene::Mesh& m = s.objects.at(0).mesh;
  const float hw = 0.5f * float(d->width), hh = 0.5f * float(d->height);
  const float sy = software::kFramebufferYZeroTop ? -hh : hh;
  for (const glm::uvec3& tri : m.triangles) {
    std::array<software::WindowVertex, 3> win;
    std::array<glm::vec4, 3> clip;
    std::array<std::array<scene::Vec3<float>, 3>, 3> attr;
    bool inside = true;
    for (int k = 0; k < 3; ++k) {
      const unsigned v = tri[k];
      clip[k] = mvp * glm::vec4(glm::vec3(m.positions[v]), 1.0f);
      inside = inside && clip[k].w > 0.0f && software::outcode(clip[k]) == 0;
      const float iw = 1.0f / clip[k].w;
      win[k] = {clip[k].x * iw * hw + hw, clip[k].y * iw * sy + hh, clip[k].z * iw * 0.5f + 0.5f};
      attr[k][software::kPosition] = scene::Vec3<float>(m.positions[v]);
      attr[k][software::kNormal] = scene::Vec3<float>(m.normals[v]);
      attr[k][software::kColour] = scene::Vec3<float>(1.0f);
    }
    if (!inside) continue;
    d->windows.push_back(win);
    d->clips.push_back(clip);
    d->attrs.push_back(attr);
  }
  d->terms.push_back(scene::makePhongTerms<float>(s.objects[0].material, s, scene::Terms{}));
  d->bins.resize(
      static_cast<std::size_t>((d->height + software::kBandRows - 1) / software::kBandRows));
  d->binIds.resize(d->bins.size());
  d->depth.resize(static_cast<std::size_t>(d->width) * d->height);
  d->winner.resize(d->depth.size());
  d->scene = std::move(s);
  setup(*d);
  bin(*d);
  rasterize(*d);
  return d;
}

StageData* stageData(int index) {
  static const std::unique_ptr<StageData> sphere =
      prepare(scene::loadScene(std::string(PHONGDIFF_SOURCE_DIR) + "/bench/scenes/sphere_1m.json"));
  static const std::unique_ptr<StageData> h3 = [] {
    const std::string path = std::string(PHONGDIFF_SHARED_DATA) + "/h3/scene.json";
    return std::filesystem::exists(path) ? prepare(scene::loadScene(path)) : nullptr;
  }();
  return index == 0 ? sphere.get() : h3.get();
}

StageData* dataOrSkip(benchmark::State& state) {
  StageData* d = stageData(static_cast<int>(state.range(0)));
  if (!d)
    state.SkipWithError("the course scene h3 is absent");
  else
    state.SetLabel(d->scene.name + ", " + std::to_string(d->windows.size()) + " triangles");
  return d;
}

void BM_Setup(benchmark::State& state) {
  if (StageData* d = dataOrSkip(state))
    for (auto _ : state) setup(*d);
}

// setupTriangle alone (no perspective planes) over every triangle, the accepted ones and
// their setup order kept in arrays; the same through setupTriangles8Avx2, eight at a time,
// with the packing of its input and the compaction of its output timed too.
void BM_SetupEdges(benchmark::State& state) {
  if (StageData* d = dataOrSkip(state)) {
    std::vector<RasterTriangle> raster(d->windows.size());
    std::vector<std::uint8_t> swapped(d->windows.size());
    for (auto _ : state) {
      std::size_t n = 0;
      for (const auto& w : d->windows) {
        std::array<int, 3> order;
        if (!software::setupTriangle(w, d->width, d->height, raster[n], order)) continue;
        swapped[n++] = order[0] == 1;
      }
      benchmark::DoNotOptimize(n);
      benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(d->windows.size()));
  }
}

// Second argument 1: the input packed into WindowTriangles8 before the timing (the cost of
// the setup alone), else packed in the loop from the AoS window vertices.
void BM_SetupEdges8(benchmark::State& state) {
  if (!software::avx2Supported()) return state.SkipWithError("no AVX2 on this CPU");
  if (StageData* d = dataOrSkip(state)) {
    const std::size_t size = d->windows.size();
    auto pack = [&](std::size_t t, software::WindowTriangles8& in) {
      for (std::size_t i = 0; i < 8 && t + i < size; ++i)
        for (int k = 0; k < 3; ++k) {
          in.x[k][i] = d->windows[t + i][k].x;
          in.y[k][i] = d->windows[t + i][k].y;
          in.z[k][i] = d->windows[t + i][k].z;
        }
    };
    const bool prepacked = state.range(1) != 0;
    std::vector<software::WindowTriangles8> packed(prepacked ? (size + 7) / 8 : 0);
    for (std::size_t b = 0; b < packed.size(); ++b) pack(8 * b, packed[b]);
    std::vector<RasterTriangle> raster(size);
    std::vector<std::uint8_t> swapped(size);
    for (auto _ : state) {
      std::size_t n = 0;
      for (std::size_t t = 0; t < size; t += 8) {
        const int count = int(std::min<std::size_t>(8, size - t));
        software::WindowTriangles8 local;
        const software::WindowTriangles8* in = &local;
        if (prepacked)
          in = &packed[t / 8];
        else
          pack(t, local);
        // Set up in place at raster[n..n + count) (n <= t: there is room), then the accepted
        // lanes moved down over the rejected ones.
        unsigned flipped;
        const unsigned accepted = software::setupTriangles8Avx2(*in, count, d->width, d->height,
                                                                raster.data() + n, &flipped);
        std::size_t j = n;
        for (unsigned m = accepted; m != 0; m &= m - 1) {
          const int i = __builtin_ctz(m);
          if (n + i != j) raster[j] = raster[n + i];
          swapped[j++] = (flipped >> i) & 1u;
        }
        n = j;
      }
      benchmark::DoNotOptimize(n);
      benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(size));
  }
}

void BM_Bin(benchmark::State& state) {
  if (StageData* d = dataOrSkip(state))
    for (auto _ : state) bin(*d);
}

void BM_Rasterize(benchmark::State& state) {
  if (StageData* d = dataOrSkip(state))
    for (auto _ : state) rasterize(*d);
}

void BM_Shade(benchmark::State& state) {
  if (StageData* d = dataOrSkip(state)) {
    core::Image image(d->width, d->height);
    image.primitive.assign(image.rgba.size() / 4, -1);  // as the pipeline hands it over
    for (auto _ : state) shade(*d, image);
  }
}

// The float vertex stage's transform (clip, screen vertex, outcode, snapped y) of
// state.range(0) random vertices in and around a perspective view, scalar and AVX2.
template <bool Avx2>
void BM_VertexTransformOf(benchmark::State& state) {
  if (Avx2 && !software::avx2Supported()) return state.SkipWithError("no AVX2 on this CPU");
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> unit(-1.2f, 1.2f);
  std::vector<glm::vec3> positions(n);
  for (glm::vec3& p : positions) p = glm::vec3(unit(rng), unit(rng), unit(rng));
  const glm::mat4 mvp = glm::perspective(0.8f, 16.0f / 9.0f, 0.1f, 100.0f) *
                        glm::lookAt(glm::vec3(1, 2, 3), glm::vec3(0), glm::vec3(0, 1, 0));
  std::vector<software::ScreenVertex<float>> screen(n);
  std::vector<std::uint32_t> code(n);
  std::vector<std::int32_t> fixedY(n);
  for (auto _ : state) {
    (Avx2 ? software::transformVerticesAvx2 : software::transformVertices)(
        mvp, positions.data(), n, 1920, 1080, 1u << 31, screen.data(), code.data(), fixedY.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(n));
}
void BM_VertexTransform(benchmark::State& state) {
  BM_VertexTransformOf<false>(state);
}
void BM_VertexTransformAvx2(benchmark::State& state) {
  BM_VertexTransformOf<true>(state);
}

// Argument: 0 the 1M sphere at 1920x1080, 1 h3. One thread each (the pipeline runs the
// rasterization and shading bands on its pool; here they run in a row).
BENCHMARK(BM_Setup)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SetupEdges)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SetupEdges8)
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Bin)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Rasterize)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Shade)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
// Argument: the number of vertices.
BENCHMARK(BM_VertexTransform)->Arg(500000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_VertexTransformAvx2)->Arg(500000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
