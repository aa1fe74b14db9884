#pragma once
// `phongdiff regress` (docs/regress.md): renders every selected case of a suite (or runs
// its outside command), compares it with its golden, judges it by its tolerance, updates
// goldens when asked, and publishes DIR/{junit.xml, results.json, report.html} and each
// case's images as one set (core::OutputDirectory).
#include <functional>
#include <memory>
#include <string>

#include "phongdiff/report/RegressOptions.hpp"
#include "phongdiff/report/RendererMaker.hpp"
#include "phongdiff/scene/Renderer.hpp"
#include "phongdiff/scene/RendererKind.hpp"

namespace phongdiff::report {

// Throws core::InputError when a case's run with `renderer` on `scene` needs more memory
// than --max-memory allows (the app's estimate of its renderers); called for every
// selected case before anything is rendered.
using MemoryCheck = std::function<void(scene::RendererKind renderer, const scene::Scene& scene)>;

// Returns 0 when every case passed, 1 when one failed. A bad suite or scene, an unknown
// --case, a case above the memory limit or an unusable output directory throws
// core::InputError before anything is rendered or written.
int runRegress(const RegressOptions& options, const RendererMaker& makeRenderer,
               const MemoryCheck& requireMemory);

}  // namespace phongdiff::report
