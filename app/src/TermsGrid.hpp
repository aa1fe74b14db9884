#pragma once
// check --terms-grid: the course report's figure in one picture (docs/cli.md, "check").
#include "CheckCommand.hpp"
#include "phongdiff/core/OutputDirectory.hpp"
#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::app {

// Writes terms.png (rows ambient, diffuse, specular, all; per row Gouraud then Phong, each
// as software | GL | their heatmap, captioned with the PSNR) and terms.json (the figures)
// into `out`. Renders 16 images of `s` with the check's render options otherwise.
void writeTermsGrid(const CheckArgs& args, const scene::Scene& s, const core::OutputDirectory& out);

}  // namespace phongdiff::app
