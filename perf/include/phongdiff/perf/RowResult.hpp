#pragma once
// What one bench row measured: frame times, peak memory, and its error against the oracle
// and GL llvmpipe of the same case.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "phongdiff/perf/ErrorFigures.hpp"
#include "phongdiff/perf/FrameStats.hpp"

namespace phongdiff::perf {

struct RowResult {
  std::string description;  // the renderer's own (driver and threads)
  // scene::Renderer::provenance(): a GL row's gl_platform, gl_device, ... (docs/metrics.md)
  std::vector<std::pair<std::string, std::string>> provenance;
  FrameStats times;
  double prepareMs = 0.0;
  std::uint64_t peakRssBytes = 0;  // of the row's process (docs/performance.md)
  // Empty: not compared (the reference itself, or the reference did not run).
  std::optional<ErrorFigures> vsOracle, vsLlvmpipe;
  std::string error;  // non-empty: the row could not run, nothing else is set
};

}  // namespace phongdiff::perf
