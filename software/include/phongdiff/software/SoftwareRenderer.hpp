#pragma once
// The software rasterizer (docs/rasterization.md): llvmpipe's coverage and depth rules, the
// shared Phong model, float shading (the product) or double shading (the oracle).
#include <memory>
#include <string>

#include "phongdiff/scene/PixelExplanation.hpp"
#include "phongdiff/scene/Renderer.hpp"
#include "phongdiff/software/SimdKernel.hpp"

namespace phongdiff::core {
class ThreadPool;
}

namespace phongdiff::software {

// Double is the oracle: same coverage and visibility, double shading, exact libm.
enum class Precision { Float, Double };

class PipelineBase;

class SoftwareRenderer final : public scene::Renderer {
 public:
  // `kernel` where the CPU can run it, else the scalar one (usableSimdKernel).
  explicit SoftwareRenderer(Precision precision = Precision::Float,
                            SimdKernel kernel = defaultSimdKernel());
  ~SoftwareRenderer() override;

  // Converts the scene once and starts RenderOptions::threads threads (0: one per
  // hardware thread; at most 256). Throws core::InputError for a negative thread
  // count or a scene it cannot render.
  void prepare(const scene::Scene& scene, const scene::RenderOptions& options) override;
  core::Image render() override;               // fills rgba and primitive
  void renderInto(core::Image& out) override;  // the same, reusing out's storage
  // "software float, 2 threads, AVX2 lanes" / "oracle double, ..., scalar"
  std::string description() const override;
  // What the last render() did at image pixel (x, y), row 0 at the top (docs/explain.md);
  // renderer "software" or "oracle". Throws std::logic_error before a render and
  // core::InputError for a pixel outside the image.
  scene::RendererExplanation explain(int x, int y) const;

 private:
  Precision precision_;
  SimdKernel kernel_;
  int threads_ = 0;
  std::unique_ptr<core::ThreadPool> pool_;
  std::unique_ptr<PipelineBase> pipeline_;
  bool rendered_ = false;  // explain() reads the last frame
  int width_ = 0, height_ = 0;
};

}  // namespace phongdiff::software
