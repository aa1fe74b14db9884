#pragma once
// For benchmarks (bench/StageBench.cpp): one frame of the software renderer run stage by
// stage, each stage timed alone, on the renderer's own code and data. To render, use
// SoftwareRenderer: a frame is these stages in a row (docs/rasterization.md section 8).
#include <memory>

#include "phongdiff/core/Image.hpp"
#include "phongdiff/scene/RenderOptions.hpp"
#include "phongdiff/scene/Scene.hpp"
#include "phongdiff/software/SimdKernel.hpp"
#include "phongdiff/software/SoftwareRenderer.hpp"

namespace phongdiff::core {
class ThreadPool;
}

namespace phongdiff::software {

enum class Stage {
  Vertices,       // transform (and gouraud's lighting) of every vertex
  Binning,        // every triangle's band span
  Rasterization,  // every band's triangles set up and rasterized, not shaded
  Bands,          // every band rasterized and shaded, as a frame does: the image
};

// The three stages of one frame, in seconds.
struct StageTimes {
  double vertices = 0.0, binning = 0.0, bands = 0.0;
};

class StageTimer {
 public:
  // Prepares `scene` as SoftwareRenderer does (RenderOptions::threads threads, the same
  // errors) and renders one frame, so that every stage has its inputs.
  StageTimer(const scene::Scene& scene, const scene::RenderOptions& options,
             Precision precision = Precision::Float, SimdKernel kernel = defaultSimdKernel());
  ~StageTimer();
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

  // Runs `stage` over the whole frame from what the stages before it last made, and
  // returns its wall time in seconds. The bands' shading alone is Bands - Rasterization.
  double run(Stage stage);
  // Vertices, Binning and Bands in a row: one frame.
  StageTimes frame();
  // The image the last Bands made.
  const core::Image& image() const { return image_; }

 private:
  std::unique_ptr<core::ThreadPool> pool_;
  std::unique_ptr<PipelineBase> pipeline_;
  core::Image image_;
};

}  // namespace phongdiff::software
