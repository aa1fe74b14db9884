#pragma once
// check's metrics.json (docs/cli.md): the scene, each renderer's description and frame
// times, software against GL, both against the oracle, the tolerance and the verdict.
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "phongdiff/compare/Metrics.hpp"
#include "phongdiff/report/Provenance.hpp"
#include "phongdiff/report/Tolerance.hpp"
#include "phongdiff/report/Verdict.hpp"
#include "phongdiff/scene/RenderOptions.hpp"
#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::report {

// One renderer's part of a check: what it says it is and how long its frames took.
struct RendererRun {
  std::string description;
  double frameMsMedian = 0.0;
  double frameMsMin = 0.0;
  std::size_t frames = 0;
  ProvenanceKeys provenance;  // GL: its platform and device (docs/metrics.md)
};

struct CheckRecord {
  const scene::Scene* scene = nullptr;  // as rendered (its size included)
  scene::Shading shading = scene::Shading::Phong;
  RendererRun software, gl, oracle;
  compare::Metrics metrics;                       // software against GL
  compare::Figures softwareVsOracle, glVsOracle;  // all pixels
  Tolerance tolerance;
  Verdict verdict;
};

// {scene {name, file, width, height, triangles, near, far}, shading, renderers {software,
// gl, oracle: {description, frame_ms_median, frame_ms_min, frames, and the provenance
// keys}}, metrics, vs_oracle
// {software, gl}, tolerance, verdict, pass}.
nlohmann::json checkJson(const CheckRecord& record);

}  // namespace phongdiff::report
