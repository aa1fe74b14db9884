#pragma once
// `phongdiff bench SCENE... --out DIR`: speed against error (docs/performance.md). Parses
// into perf::BenchOptions, runs perf::runBench, writes bench.json / .csv / .md and has
// scripts/plot-bench.py draw the plots.
#include <string>
#include <vector>

#include "Command.hpp"
#include "GlOptionGroup.hpp"
#include "MemoryOption.hpp"
#include "phongdiff/gl_reference/GlOptions.hpp"
#include "phongdiff/perf/BenchOptions.hpp"

namespace phongdiff::app {

struct BenchArgs {
  perf::BenchOptions options;
  std::string shaders = "phong,gouraud";
  std::string out = "phongdiff-bench";
  std::string glTimer;         // "": next to phongdiff (build tree), "none": no such row
  std::string plotScript;      // "": the one of the source tree
  gl_reference::GlOptions gl;  // the GL rows' platform and device (--gl-platform, --gl-device)
};

class BenchCommand final : public Command {
 public:
  CLI::App& addTo(CLI::App& cli) override;
  int run() override;

 private:
  BenchArgs args_;
  std::string terms_ = "ambient,diffuse,specular", size_;
  CLI::Option* sizeOption_ = nullptr;
  GlOptionGroup gl_;
  MemoryOption memory_;
};

// 0, or 3 when a row could not run.
int runBench(BenchArgs args);

}  // namespace phongdiff::app
