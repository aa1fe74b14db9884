#include "phongdiff/perf/BenchRun.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>

#include "ExternalTimer.hpp"
#include "MachineInfo.hpp"
#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/perf/RawImageFile.hpp"

namespace phongdiff::perf {

namespace {

// The reference images of one case, removed when the case is done.
class CaseImages {
 public:
  CaseImages() {
    const std::string base = (std::filesystem::temp_directory_path() /
                              ("phongdiff-bench-" + std::to_string(getpid()) + "-"))
                                 .string();
    oracle = base + "oracle.raw";
    llvmpipe = base + "llvmpipe.raw";
    timer = base + "timer.raw";
  }
  ~CaseImages() {
    std::error_code ignored;
    std::filesystem::remove(oracle, ignored);
    std::filesystem::remove(llvmpipe, ignored);
    std::filesystem::remove(timer, ignored);
  }
  CaseImages(const CaseImages&) = delete;
  CaseImages& operator=(const CaseImages&) = delete;
  std::string oracle, llvmpipe, timer;
};

// The oracle row ran before llvmpipe had an image: its vs_llvmpipe is filled in here, by
// the parent, once the case's rows are done (so no row's process holds these images).
void compareOracleWithLlvmpipe(CaseResult& c, const CaseImages& images) {
  for (std::size_t i = 0; i < c.specs.size(); ++i) {
    if (!c.specs[i].isOracle() || !c.rows[i].error.empty()) continue;
    if (!std::filesystem::exists(images.oracle) || !std::filesystem::exists(images.llvmpipe))
      return;
    c.rows[i].vsLlvmpipe =
        errorFigures(compare::compare(readRawImage(images.oracle), readRawImage(images.llvmpipe),
                                      {.ssim = false})
                         .metrics);
  }
}

}  // namespace

bool BenchResult::anyRowFailed() const {
  for (const CaseResult& c : cases)
    for (const RowResult& r : c.rows)
      if (!r.error.empty()) return true;
  return false;
}

BenchResult runBench(const BenchOptions& options, const RendererFactory& factory,
                     const std::function<void(const std::string&)>& progress) {
  const std::vector<BenchCase> cases = benchCases(options);
  std::size_t total = 0, done = 0;
  for (const BenchCase& c : cases) total += c.rows.size();
  BenchResult result;
  result.machine = machineInfo();
  result.threads = benchThreads(options);
  result.frames = options.frames;
  result.warmup = options.warmup;
  for (const BenchCase& c : cases) {
    CaseResult out;
    out.group = c.group;
    out.name = c.name;
    out.sceneFile = c.sceneFile;
    out.shading = c.shading;
    out.specs = c.rows;
    const CaseImages images;
    RowContext ctx;
    ctx.factory = factory;
    ctx.frames = options.frames;
    ctx.warmup = options.warmup;
    ctx.rowSeconds = options.rowSeconds;
    ctx.oracleImage = images.oracle;
    ctx.llvmpipeImage = images.llvmpipe;
    ctx.timerImage = images.timer;
    ctx.timerPlatform = options.glPlatform;
    {
      const scene::Scene s = c.load();  // freed before the next case forks its rows
      out.triangles = s.triangleCount();
      out.width = s.image.width;
      out.height = s.image.height;
      out.memoryBoundBytes = memoryBound(s);
      for (const RowSpec& spec : c.rows) {
        char line[256];
        std::snprintf(line, sizeof line, "[%zu/%zu] %s %s: %s", ++done, total, c.name.c_str(),
                      shadingWord(c.shading), spec.label().c_str());
        progress(std::string(line) + " ...");
        const RowResult r = spec.renderer == "gl_frame_timer"
                                ? runExternalTimer(options.glFrameTimer, c.sceneFile, s.image.width,
                                                   s.image.height, spec, ctx)
                                : runRowProcess(s, spec, ctx);
        if (!r.error.empty())
          progress(std::string(line) + ": FAILED: " + r.error);
        else {
          std::snprintf(line + std::strlen(line), sizeof line - std::strlen(line),
                        ": %.3f ms (n=%d)", r.times.medianMs, r.times.frames);
          progress(line);
        }
        if (spec.isLlvmpipe() && r.error.empty() && !result.machine.contains("gl")) {
          result.machine["gl"] = r.description;
          for (const auto& [key, value] : r.provenance) result.machine[key] = value;
        }
        if (spec.renderer == "software" && r.error.empty() && !result.machine.contains("software"))
          result.machine["software"] = r.description;
        out.rows.push_back(r);
      }
    }
    compareOracleWithLlvmpipe(out, images);
    result.cases.push_back(std::move(out));
  }
  return result;
}

}  // namespace phongdiff::perf
