#pragma once
// The memory checks of the runs that hold more than one render (docs/reliability.md):
// refused (core::InputError, exit 2) before anything is rendered when above --max-memory.
#include <string>

#include "phongdiff/compare/Heatmap.hpp"
#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::app {

// check and accuracy: a run of software, GL and oracle on `scene`: the renderers (one at
// a time, or all three when `renderersKept`), their three images, comparisons and written
// outputs. `what` names the run in the message.
void requireThreeRendererRun(const scene::Scene& scene, const std::string& what,
                             bool renderersKept);

// check --terms-grid's figure (report::writeTermsFigure): one renderer at a time, the two
// images of a cell and their comparison, and the figure's eight triptychs.
void requireTermsFigureRun(const scene::Scene& scene, const compare::HeatmapOptions& pictures);

}  // namespace phongdiff::app
