#include "RunMemory.hpp"

#include <algorithm>

#include "phongdiff/compare/ComparisonMemory.hpp"
#include "phongdiff/compare/TriptychGrid.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/core/TextFormat.hpp"
#include "phongdiff/renderers/RendererFactory.hpp"
#include "phongdiff/scene/ImageSize.hpp"

namespace phongdiff::app {

void requireThreeRendererRun(const scene::Scene& scene, const std::string& what,
                             bool renderersKept) {
  using scene::RendererKind;
  const std::uint64_t sw = renderers::rendererMemoryNeed(RendererKind::Software, scene);
  const std::uint64_t gl = renderers::rendererMemoryNeed(RendererKind::Gl, scene);
  const std::uint64_t oracle = renderers::rendererMemoryNeed(RendererKind::Oracle, scene);
  const std::uint64_t held = renderersKept ? sw + gl + oracle : std::max({sw, gl, oracle});
  const int w = scene.image.width, h = scene.image.height;
  core::MemoryBudget::require(held + 3 * compare::imageNeed(w, h) + compare::comparisonNeed(w, h) +
                                  compare::imageWriteNeed(w, h),
                              "a " + core::sizeText(w, h) + " " + what + " of " +
                                  std::to_string(scene.triangleCount()) +
                                  " triangles (three renders, their comparison and outputs)");
}

void requireTermsFigureRun(const scene::Scene& scene, const compare::HeatmapOptions& pictures) {
  using scene::RendererKind;
  const std::uint64_t renderer =
      std::max(renderers::rendererMemoryNeed(RendererKind::Software, scene),
               renderers::rendererMemoryNeed(RendererKind::Gl, scene));
  const int w = scene.image.width, h = scene.image.height;
  core::MemoryBudget::require(renderer + 2 * compare::imageNeed(w, h) +
                                  compare::comparisonNeed(w, h) +
                                  compare::triptychGridNeed(w, h, pictures, 8),
                              "the terms figure of a " + core::sizeText(w, h) + " scene of " +
                                  std::to_string(scene.triangleCount()) +
                                  " triangles (16 renders, one cell at a time, and 8 strips)");
}

}  // namespace phongdiff::app
