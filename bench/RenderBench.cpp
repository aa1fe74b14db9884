// Frame time of each renderer on the default scene and, when present, the course
// scene h3, for each shading: one frame per iteration, prepare() outside the loop
// (as `phongdiff render --repeat`). Run: build/bench/render_bench
// Compare renderers by the ratio of their times within one run, never across runs.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

#include "phongdiff/gl_reference/GlRenderer.hpp"
#include "phongdiff/scene/SceneLoader.hpp"
#include "phongdiff/software/SoftwareRenderer.hpp"

namespace {

using namespace phongdiff;

const scene::Scene& sceneNamed(int index) {
  static const scene::Scene defaultScene = scene::defaultScene();
  static const std::unique_ptr<scene::Scene> h3 = [] {
    const std::string path = std::string(PHONGDIFF_SHARED_DATA) + "/h3/scene.json";
    return std::filesystem::exists(path) ? std::make_unique<scene::Scene>(scene::loadScene(path))
                                         : nullptr;
  }();
  if (index == 1) return h3 ? *h3 : defaultScene;
  return defaultScene;
}

bool sceneAvailable(int index) {
  return index == 0 ||
         std::filesystem::exists(std::string(PHONGDIFF_SHARED_DATA) + "/h3/scene.json");
}

scene::Renderer& renderer(int kind) {
  static software::SoftwareRenderer softwareFloat(software::Precision::Float);
  static software::SoftwareRenderer oracle(software::Precision::Double);
  static gl_reference::GlRenderer gl(gl_reference::GlBackend::Llvmpipe);
  if (kind == 0) return softwareFloat;
  if (kind == 1) return oracle;
  return gl;
}

// Arguments: renderer (0 software, 1 oracle, 2 GL), scene (0 default, 1 h3), shading.
void BM_Frame(benchmark::State& state) {
  const int kind = static_cast<int>(state.range(0));
  const int sceneIndex = static_cast<int>(state.range(1));
  if (!sceneAvailable(sceneIndex)) {
    state.SkipWithError("the course scene h3 is absent (PHONGDIFF_SHARED_DATA/h3/scene.json)");
    return;
  }
  scene::RenderOptions options;
  options.shading = static_cast<scene::Shading>(state.range(2));
  scene::Renderer& r = renderer(kind);
  r.prepare(sceneNamed(sceneIndex), options);
  benchmark::DoNotOptimize(r.render());  // warm-up: shader JIT, first-touch memory
  for (auto _ : state) benchmark::DoNotOptimize(r.render());
  static const char* kinds[] = {"software", "oracle", "gl"};
  static const char* scenes[] = {"default", "h3"};
  static const char* shadings[] = {"gouraud", "phong", "flat"};
  state.SetLabel(std::string(kinds[kind]) + " " + scenes[sceneIndex] + " " +
                 shadings[state.range(2)]);
}

BENCHMARK(BM_Frame)
    ->ArgsProduct({{0, 1, 2}, {0, 1}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
