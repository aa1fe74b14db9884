#pragma once
// What every renderer made of one pixel (docs/explain.md): software, GL and the oracle,
// each rendering the scene and explaining the pixel in turn.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "phongdiff/gl_reference/GlOptions.hpp"
#include "phongdiff/scene/PixelExplanation.hpp"
#include "phongdiff/scene/RenderOptions.hpp"
#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::renderers {

struct PixelExplanations {
  std::vector<scene::RendererExplanation> renderers;  // software, gl, oracle
  // What made GL's: its description and provenance keys (platform, device, ...).
  std::string glDescription;
  std::vector<std::pair<std::string, std::string>> glProvenance;
};

// The explanations of pixel (x, y) (row 0 at the top) of `scene` rendered with `options`,
// in the order software, gl, oracle; GL on `backend`, on the platform and device of `gl`.
// One renderer at a time, within the memory budget (explainMemoryNeed). Throws
// core::OptionError("pixel") for a pixel outside the image, core::MemoryBudget's error when
// the budget is too small, gl_reference::GlError when GL cannot run here.
PixelExplanations explainPixel(const scene::Scene& scene, const scene::RenderOptions& options,
                               const std::string& backend, const gl_reference::GlOptions& gl, int x,
                               int y);

// The peak memory explainPixel holds (the scene excluded): the largest of the renderers,
// GL with its four RGBA32F explain attachments.
std::uint64_t explainMemoryNeed(const scene::Scene& scene);

}  // namespace phongdiff::renderers
