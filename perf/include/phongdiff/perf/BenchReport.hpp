#pragma once
// The three forms of a bench result (docs/performance.md): bench.json (everything; what
// scripts/plot-bench.py reads), bench.csv (one line per row) and bench.md (a table per case).
#include <string>

#include <nlohmann/json.hpp>

#include "phongdiff/perf/BenchRun.hpp"

namespace phongdiff::perf {

nlohmann::json benchJson(const BenchResult& result);
std::string benchCsv(const BenchResult& result);
std::string benchMarkdown(const BenchResult& result);

}  // namespace phongdiff::perf
