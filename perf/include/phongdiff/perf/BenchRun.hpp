#pragma once
// `phongdiff bench`: every case of the matrix, row by row, each row in its own process
// (RowProcess.hpp), with a progress line per row.
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "phongdiff/perf/BenchMatrix.hpp"
#include "phongdiff/perf/BenchOptions.hpp"
#include "phongdiff/perf/RowProcess.hpp"
#include "phongdiff/perf/RowResult.hpp"

namespace phongdiff::perf {

struct CaseResult {
  std::string group, name, sceneFile;
  scene::Shading shading = scene::Shading::Phong;
  std::size_t triangles = 0;
  int width = 0, height = 0;
  std::uint64_t memoryBoundBytes = 0;  // memoryBound(scene)
  std::vector<RowSpec> specs;
  std::vector<RowResult> rows;  // one per spec
};

struct BenchResult {
  nlohmann::json machine;  // machineInfo() plus threads and the GL driver
  int threads = 0, frames = 0, warmup = 0;
  std::vector<CaseResult> cases;
  std::vector<std::string> plots;  // file names in the output directory
  bool anyRowFailed() const;
};

// `progress` gets one line per row ("[3/27] h3 phong: software 1t ...").
BenchResult runBench(const BenchOptions& options, const RendererFactory& factory,
                     const std::function<void(const std::string&)>& progress);

}  // namespace phongdiff::perf
