#include "phongdiff/software/SoftwareRenderer.hpp"
#include "phongdiff/core/TextFormat.hpp"

#include <algorithm>
#include <stdexcept>
#include <thread>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/OptionError.hpp"
#include "phongdiff/core/ThreadPool.hpp"
#include "phongdiff/software/Pipeline.hpp"
#include "phongdiff/software/ShadingKernel.hpp"

namespace phongdiff::software {

namespace {
// More threads than this cannot help (a 512-row image has 32 bands) and would only
// exhaust resources on a mistyped --threads.
constexpr int kMaxThreads = 256;
}  // namespace

SoftwareRenderer::SoftwareRenderer(Precision precision) : precision_(precision) {}

SoftwareRenderer::~SoftwareRenderer() = default;

void SoftwareRenderer::prepare(const scene::Scene& scene, const scene::RenderOptions& options) {
  if (options.threads < 0)
    throw core::OptionError("threads",
                            "expected a thread count >= 0 (0: all hardware threads), got " +
                                std::to_string(options.threads));
  int threads = options.threads;
  if (threads == 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, kMaxThreads);
  pipeline_.reset();
  rendered_ = false;
  width_ = scene.image.width;
  height_ = scene.image.height;
  if (precision_ == Precision::Float)
    pipeline_ = std::make_unique<Pipeline<float>>(scene, options);
  else
    pipeline_ = std::make_unique<Pipeline<double>>(scene, options);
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
  // The kernels chosen at run time (ShadingKernel.hpp): the build itself is baseline x86-64.
  const char* kernels = shadingKernel() == ShadingKernel::Scalar ? "scalar" : "AVX2 lanes";
  return kind + ", " + std::to_string(threads_) + (threads_ == 1 ? " thread" : " threads") + ", " +
         kernels;
}

}  // namespace phongdiff::software
