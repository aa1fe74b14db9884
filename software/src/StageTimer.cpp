#include "phongdiff/software/StageTimer.hpp"

#include <chrono>

#include "Pipeline.hpp"
#include "RenderThreads.hpp"
#include "phongdiff/core/ThreadPool.hpp"

namespace phongdiff::software {

StageTimer::StageTimer(const scene::Scene& scene, const scene::RenderOptions& options,
                       Precision precision, SimdKernel kernel)
    : pool_(std::make_unique<core::ThreadPool>(renderThreads(options.threads))),
      pipeline_(makePipeline(scene, options, precision, kernel)) {
  pipeline_->render(*pool_, image_);
}

StageTimer::~StageTimer() = default;

double StageTimer::run(Stage stage) {
  const auto start = std::chrono::steady_clock::now();
  switch (stage) {
    case Stage::Vertices:
      pipeline_->vertexStage(*pool_);
      break;
    case Stage::Binning:
      pipeline_->binning(*pool_);
      break;
    case Stage::Rasterization:
      pipeline_->rasterizeBands(*pool_);
      break;
    case Stage::Bands:
      pipeline_->bands(*pool_, image_);
      break;
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

StageTimes StageTimer::frame() {
  StageTimes t;
  t.vertices = run(Stage::Vertices);
  t.binning = run(Stage::Binning);
  t.bands = run(Stage::Bands);
  return t;
}

}  // namespace phongdiff::software
