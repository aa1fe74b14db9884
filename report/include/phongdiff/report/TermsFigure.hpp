#pragma once
// The course report's figure in one picture (check --terms-grid, docs/cli.md): per term
// (ambient, diffuse, specular, then all) a row, and in it Gouraud then Phong, each as
// software | GL | their heatmap, captioned with the PSNR of software against GL.
#include <string>

#include "phongdiff/compare/Heatmap.hpp"
#include "phongdiff/core/OutputDirectory.hpp"
#include "phongdiff/report/RendererMaker.hpp"
#include "phongdiff/scene/RenderOptions.hpp"
#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::report {

// Renders the 16 images of `scene` (`options` but for terms and shading; GL on
// `backend`), one renderer at a time, and writes terms.png and terms.json (per cell the
// terms, shading, PSNR, null when equal, largest error, coverage and visibility
// mismatch) into `out`. The caller checks the memory first (compare::triptychGridNeed).
void writeTermsFigure(const scene::Scene& scene, const scene::RenderOptions& options,
                      const std::string& backend, const RendererMaker& makeRenderer,
                      const compare::HeatmapOptions& pictures, const core::OutputDirectory& out);

}  // namespace phongdiff::report
