#include "phongdiff/software/SoftwareRenderer.hpp"

#include <stdexcept>

#include "Pipeline.hpp"
#include "RenderThreads.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/TextFormat.hpp"
#include "phongdiff/core/ThreadPool.hpp"

namespace phongdiff::software {

SoftwareRenderer::SoftwareRenderer(Precision precision, SimdKernel kernel)
    : precision_(precision), kernel_(usableSimdKernel(kernel)) {}

SoftwareRenderer::~SoftwareRenderer() = default;

void SoftwareRenderer::prepare(const scene::Scene& scene, const scene::RenderOptions& options) {
  const int threads = renderThreads(options.threads);
  pipeline_.reset();
  rendered_ = false;
  width_ = scene.image.width;
  height_ = scene.image.height;
  pipeline_ = makePipeline(scene, options, precision_, kernel_);
  if (!pool_ || pool_->size() != threads) {
    pool_.reset();
    pool_ = std::make_unique<core::ThreadPool>(threads);
  }
  threads_ = threads;
}

core::Image SoftwareRenderer::render() {
  core::Image image;
  renderInto(image);
  return image;
}

void SoftwareRenderer::renderInto(core::Image& out) {
  if (!pipeline_) throw std::logic_error("SoftwareRenderer::render() called before prepare()");
  pipeline_->render(*pool_, out);
  rendered_ = true;
}

scene::RendererExplanation SoftwareRenderer::explain(int x, int y) const {
  if (!pipeline_ || !rendered_)
    throw std::logic_error("SoftwareRenderer::explain() called before render()");
  if (x < 0 || y < 0 || x >= width_ || y >= height_)
    throw core::InputError("pixel " + std::to_string(x) + "," + std::to_string(y) +
                           ": outside the " + core::sizeText(width_, height_) + " image");
  scene::RendererExplanation e = pipeline_->explain(x, y);
  e.renderer = precision_ == Precision::Float ? "software" : "oracle";
  return e;
}

std::string SoftwareRenderer::description() const {
  const std::string kind = precision_ == Precision::Float ? "software float" : "oracle double";
  if (threads_ == 0) return kind;
  // The kernels chosen at run time (SimdKernel.hpp): the build itself is baseline x86-64.
  const char* kernels = kernel_ == SimdKernel::Scalar ? "scalar" : "AVX2 lanes";
  return kind + ", " + std::to_string(threads_) + (threads_ == 1 ? " thread" : " threads") + ", " +
         kernels;
}

}  // namespace phongdiff::software
