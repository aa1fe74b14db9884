#include "BenchCommand.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "ExitCode.hpp"
#include "OptionParsing.hpp"
#include "OutputChecks.hpp"
#include "SelfExecutable.hpp"
#include "phongdiff/core/AtomicFile.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/OutputDirectory.hpp"
#include "phongdiff/perf/BenchReport.hpp"
#include "phongdiff/perf/BenchRun.hpp"
#include "phongdiff/renderers/RendererFactory.hpp"
#include "phongdiff/report/ShellCommand.hpp"

namespace phongdiff::app {

CLI::App& BenchCommand::addTo(CLI::App& cli) {
  CLI::App& cmd = *cli.add_subcommand(
      "bench", "frame time against error of every renderer, in one run (docs/performance.md)");
  perf::BenchOptions& o = args_.options;
  cmd.add_option("scenes", o.scenes, "scene files ('default': the built-in one)");
  cmd.add_option("--out", args_.out, "output directory, replaced as a whole")
      ->capture_default_str();
  cmd.add_option("--shaders", args_.shaders, "comma-separated shadings to measure")
      ->capture_default_str();
  cmd.add_option("--terms", terms_, "comma-separated subset of ambient,diffuse,specular")
      ->capture_default_str();
  sizeOption_ = cmd.add_option("--size", size_, "override the image size, WxH");
  cmd.add_option("--frames", o.frames, "timed frames per row")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd.add_option("--warmup", o.warmup, "untimed frames before them")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  cmd.add_option("--threads", o.threads, "N of the N-thread rows and LP_NUM_THREADS (0: all cores)")
      ->check(CLI::Range(0, 256));
  cmd.add_option("--row-seconds", o.rowSeconds,
                 "a row stops timing after this many seconds once it has 3 frames")
      ->check(finiteNumber(0.0, 1e6, ">= 0"))
      ->capture_default_str();
  cmd.add_flag("--quick", o.quick, "the small matrix (CI and tests)");
  cmd.add_flag("--scaling", o.scaling, "add the sweeps: triangles 1k..1M and pixels 256^2..4096^2");
  cmd.add_option("--gl-timer", args_.glTimer,
                 "the independent GL timing program (default: bench/gl_frame_timer of the build; "
                 "'none': no such row)");
  cmd.add_option("--plot-script", args_.plotScript, "scripts/plot-bench.py to draw with");
  gl_.addTo(cmd);
  memory_.addTo(cmd);
  return cmd;
}

int BenchCommand::run() {
  memory_.apply();
  args_.gl = gl_.apply();
  args_.options.terms = parseTerms(terms_);
  if (sizeOption_->count() > 0) args_.options.size = parseSize(size_);
  return runBench(args_);
}

namespace {

namespace fs = std::filesystem;

constexpr const char* kJson = "bench.json";
const std::vector<std::string> kPlots = {"speed_vs_error.png", "scaling_triangles.png",
                                         "scaling_pixels.png"};

std::vector<scene::Shading> parseShaders(const std::string& text) {
  std::vector<scene::Shading> out;
  std::stringstream words(text);
  std::string w;
  while (std::getline(words, w, ',')) {
    bool known = false;
    for (const auto& entry : scene::kShadingWords)
      if (entry.first == w) {
        out.push_back(entry.second);
        known = true;
      }
    if (!known)
      throw core::InputError(
          "--shaders: expected a comma-separated list of gouraud, phong, "
          "flat, got '" +
          shortText(text) + "'");
  }
  if (out.empty()) throw core::InputError("--shaders: expected at least one shading, got ''");
  return out;
}

fs::path executableDir() {
  const std::string self = selfExecutable("");
  return self.empty() ? fs::path(".") : fs::path(self).parent_path();
}

// The Debian python first: python3-matplotlib installs there, a user's python3 on PATH
// (pyenv, a venv) may not have it. PHONGDIFF_PYTHON overrides.
std::string pythonProgram() {
  if (const char* p = std::getenv("PHONGDIFF_PYTHON"); p && *p) return p;
  if (fs::exists("/usr/bin/python3")) return "/usr/bin/python3";
  return "python3";
}

// The plots, drawn into the staging directory; their names, or none when matplotlib is
// missing (exit 3 of the script) or the script fails: the tables are the measurement and
// are written all the same, with the reason on stderr.
std::vector<std::string> drawPlots(const std::string& script, const std::string& dir) {
  const std::string command =
      report::shellQuote(pythonProgram()) + " " + report::shellQuote(script) + " " +
      report::shellQuote((fs::path(dir) / kJson).string()) + " " + report::shellQuote(dir);
  const report::CommandOutcome o = report::runShellCommand(command, dir, 600.0);
  if (!o.ok()) {
    std::fprintf(stderr, "phongdiff bench: plots skipped: %s\n",
                 core::oneLine(o.describe()).c_str());
    return {};
  }
  std::vector<std::string> made;
  for (const std::string& p : kPlots)
    if (fs::exists(fs::path(dir) / p)) made.push_back(p);
  return made;
}

}  // namespace

int runBench(BenchArgs args) {
  perf::BenchOptions& o = args.options;
  if (o.scenes.empty() && !o.scaling)
    throw core::InputError("bench: expected at least one scene file (or 'default'), or --scaling");
  o.shadings = parseShaders(args.shaders);
  o.glPlatform = gl_reference::platformName(gl_reference::resolveGlOptions(args.gl).platform);
  if (args.glTimer.empty()) {
    const fs::path built = executableDir() / ".." / "bench" / "gl_frame_timer";
    if (fs::exists(built)) o.glFrameTimer = built.lexically_normal().string();
  } else if (args.glTimer != "none") {
    if (!fs::exists(args.glTimer))
      throw core::InputError(args.glTimer, "", "cannot find the GL frame timer program");
    o.glFrameTimer = args.glTimer;
  }
  const std::string script = args.plotScript.empty() ? PHONGDIFF_PLOT_SCRIPT : args.plotScript;
  if (!fs::exists(script)) throw core::InputError(script, "", "cannot find the plot script");
  std::vector<std::string> names = {kJson, "bench.csv", "bench.md"};
  names.insert(names.end(), kPlots.begin(), kPlots.end());
  checkNoneIsAnInput(args.out, names, o.scenes);
  core::OutputDirectory out(args.out, names);  // refused now, not after the run

  perf::BenchResult result = perf::runBench(
      o,
      [&args](const std::string& r, const std::string& b, const std::string& platform) {
        const auto kind = scene::valueOf(scene::kRendererKindWords, r);
        if (!kind) throw std::logic_error("bench: no renderer '" + r + "'");
        gl_reference::GlOptions gl = args.gl;
        if (platform == "egl") {  // the row beside OSMesa: EGL's software device
          gl.platform = gl_reference::GlPlatformChoice::Egl;
          gl.device = gl_reference::GlDevice{};
        }
        return renderers::makeRenderer(*kind, b, gl);
      },
      [](const std::string& line) { std::fprintf(stderr, "bench %s\n", line.c_str()); });
  const auto writeJson = [&] {
    out.write(kJson, [&](const std::string& path) {
      core::writeTextFileAtomic(path, perf::benchJson(result).dump(2) + "\n");
    });
  };
  writeJson();
  // Absolute: the script runs in the staging directory, a relative --out would not resolve.
  result.plots = drawPlots(fs::absolute(script).string(),
                           fs::absolute(out.file(kJson)).parent_path().string());
  writeJson();  // now with the plots' names
  out.write("bench.csv", [&](const std::string& path) {
    core::writeTextFileAtomic(path, perf::benchCsv(result));
  });
  const std::string table = perf::benchMarkdown(result);
  out.write("bench.md", [&](const std::string& path) { core::writeTextFileAtomic(path, table); });
  out.commit();
  std::printf("%s\nphongdiff bench -> %s\n", table.c_str(), args.out.c_str());
  return result.anyRowFailed() ? core::kExitRendererUnavailable : core::kExitOk;
}

}  // namespace phongdiff::app
