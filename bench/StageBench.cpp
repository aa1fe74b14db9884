// Per-stage benchmarks of the software pipeline (docs/performance.md) through its stage API
// (phongdiff/software/StageTimer.hpp): the vertex stage, binning, the bands' setup and
// rasterization, and the bands with their shading, each timed alone on the renderer's own
// code and data, one thread, with the scalar and the AVX2 kernels, gouraud and phong. The uv
// sphere of 1M triangles at 1920x1080 and, when present, the course scene h3. Not run by ctest:
//   build/bench/stage_bench [--benchmark_filter=Bands/sphere_1m]
// Names are STAGE/SCENE/SHADING/KERNEL; the bands' shading alone is Bands - Rasterization.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "phongdiff/scene/SceneLoader.hpp"
#include "phongdiff/software/SimdKernel.hpp"
#include "phongdiff/software/StageTimer.hpp"

namespace {

using namespace phongdiff;
using software::SimdKernel;
using software::Stage;

struct Case {
  std::string path;
  scene::Shading shading;
  SimdKernel kernel;
};

// The loaded scenes, kept: a pipeline refers to its scene's triangles.
const scene::Scene* loadedScene(const std::string& path) {
  static std::map<std::string, std::unique_ptr<scene::Scene>> scenes;
  std::unique_ptr<scene::Scene>& s = scenes[path];
  if (!s && std::filesystem::exists(path))
    s = std::make_unique<scene::Scene>(scene::loadScene(path));
  return s.get();
}

// The timer of one case, made when its first benchmark runs; one at a time, since the
// benchmarks run in the order they are registered, case by case.
software::StageTimer* timerFor(const Case& c) {
  static std::string key;
  static std::unique_ptr<software::StageTimer> timer;
  const std::string k =
      c.path + "/" + std::to_string(int(c.shading)) + "/" + std::to_string(int(c.kernel));
  if (k != key) {
    timer.reset();
    key = k;
    if (const scene::Scene* s = loadedScene(c.path)) {
      scene::RenderOptions o;
      o.shading = c.shading;
      o.threads = 1;
      timer = std::make_unique<software::StageTimer>(*s, o, software::Precision::Float, c.kernel);
    }
  }
  return timer.get();
}

void stageBenchmark(benchmark::State& state, Stage stage, const Case& c) {
  if (c.kernel == SimdKernel::Avx2 && !software::avx2Supported())
    return state.SkipWithError("no AVX2 on this CPU");
  software::StageTimer* timer = timerFor(c);
  if (timer == nullptr) return state.SkipWithError("the course scene h3 is absent");
  for (auto _ : state) state.SetIterationTime(timer->run(stage));
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::pair<std::string, std::string>> scenes{
      {"sphere_1m", std::string(PHONGDIFF_SOURCE_DIR) + "/bench/scenes/sphere_1m.json"},
      {"h3", std::string(PHONGDIFF_SHARED_DATA) + "/h3/scene.json"}};
  const std::vector<std::pair<const char*, Stage>> stages{{"Vertices", Stage::Vertices},
                                                          {"Binning", Stage::Binning},
                                                          {"Rasterization", Stage::Rasterization},
                                                          {"Bands", Stage::Bands}};
  for (const auto& [name, path] : scenes)
    for (const scene::Shading shading : {scene::Shading::Gouraud, scene::Shading::Phong})
      for (const SimdKernel kernel : {SimdKernel::Scalar, SimdKernel::Avx2}) {
        const Case c{path, shading, kernel};
        for (const auto& [stageName, stage] : stages) {
          const std::string title = std::string(stageName) + "/" + name + "/" +
                                    (shading == scene::Shading::Phong ? "phong" : "gouraud") + "/" +
                                    (kernel == SimdKernel::Avx2 ? "avx2" : "scalar");
          benchmark::RegisterBenchmark(title.c_str(), stageBenchmark, stage, c)
              ->UseManualTime()
              ->Unit(benchmark::kMillisecond);
        }
      }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
