#include "RegressCommand.hpp"

#include "SelfExecutable.hpp"

#include "phongdiff/compare/ComparisonMemory.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/core/TextFormat.hpp"
#include "phongdiff/renderers/RendererFactory.hpp"
#include "phongdiff/report/RegressRun.hpp"
#include "phongdiff/report/ShellCommand.hpp"
#include "phongdiff/scene/ImageSize.hpp"

namespace phongdiff::app {

CLI::App& RegressCommand::addTo(CLI::App& cli) {
  CLI::App& cmd = *cli.add_subcommand(
      "regress", "render a suite's cases, compare each with its golden; JUnit and results");
  cmd.add_option("suite", args_.suite, "suite file (.json, docs/regress.md)")->required();
  cmd.add_option("--out", args_.out, "output directory, replaced as a whole")
      ->capture_default_str();
  cmd.add_flag("--update", args_.update,
               "rewrite the goldens of failing and new cases with this run's images");
  cmd.add_flag("--update-missing", args_.updateMissing,
               "write the goldens that are absent, touch no other");
  cmd.add_option("--shard", args_.shard,
                 "run case k when k mod N = I (I/N, I from 0), for a CI matrix");
  cmd.add_option("--case", args_.caseName, "run only this case");
  gl_.addTo(cmd);
  flip_.addTo(cmd, false);
  memory_.addTo(cmd);
  return cmd;
}

int RegressCommand::run() {
  memory_.apply();
  args_.gl = gl_.apply();
  args_.flip = flip_.args(false).options;
  return runRegress(args_, program_);
}

namespace {

// One renderer at a time; the tested image, the golden, their comparison and outputs.
void requireCaseMemory(scene::RendererKind kind, const scene::Scene& s) {
  const int w = s.image.width, h = s.image.height;
  core::MemoryBudget::require(
      renderers::rendererMemoryNeed(kind, s) + 2 * compare::imageNeed(w, h) +
          compare::comparisonNeed(w, h) + compare::imageWriteNeed(w, h),
      "a " + core::sizeText(w, h) + " regress case of " + std::to_string(s.triangleCount()) +
          " triangles (" + scene::rendererKindName(kind) + ")");
}

}  // namespace

int runRegress(const RegressArgs& args, const std::string& program) {
  if (args.update && args.updateMissing)
    throw core::InputError("--update and --update-missing: give one of them");
  report::RegressOptions o;
  o.suite = args.suite;
  o.out = args.out;
  o.update = args.update          ? report::GoldenUpdate::Failing
             : args.updateMissing ? report::GoldenUpdate::Missing
                                  : report::GoldenUpdate::None;
  if (!args.shard.empty()) o.shard = report::Shard::parse(args.shard);
  o.caseName = args.caseName;
  o.flip = args.flip;
  o.version = PHONGDIFF_VERSION;
  // The command that accepts one case's image, as this program was started.
  // The GL options too, so that the golden is drawn where this run drew.
  o.updateCommand = [program, suite = args.suite, out = args.out,
                     gl = glOptionWords(args.gl)](const std::string& name) {
    return program + " regress " + report::shellQuote(suite) + " --out " + report::shellQuote(out) +
           " --case " + report::shellQuote(name) + " --update" + gl;
  };
  o.missingGoldenAdvice = "run with --update-missing";
  // Command cases call this phongdiff (PHONGDIFF, {phongdiff}), not one on PATH.
  o.executable = selfExecutable(program);
  const auto make = [&args](scene::RendererKind kind, const std::string& backend) {
    return renderers::makeRenderer(kind, backend, args.gl);
  };
  return report::runRegress(o, make, requireCaseMemory);
}

}  // namespace phongdiff::app
