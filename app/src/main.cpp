// phongdiff: the command line (docs/cli.md). Parses, dispatches, and maps failures onto
// exit codes (ExitCode.hpp); the work is in the libraries and the command files.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "AccuracyCommand.hpp"
#include "BenchCommand.hpp"
#include "Commands.hpp"
#include "DiagnoseCommand.hpp"
#include "ExitCode.hpp"
#include "ExplainCommand.hpp"
#include "OptionParsing.hpp"
#include "PictureOptionParsing.hpp"
#include "RegressCommand.hpp"
#include "phongdiff/core/CleanupOnSignal.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/report/Tolerance.hpp"

namespace {

using namespace phongdiff;

const std::vector<std::string> kCommands = {"render",  "compare", "check",    "accuracy",
                                            "regress", "explain", "diagnose", "bench"};

struct RenderWords {
  std::string terms = "ambient,diffuse,specular", size;
  CLI::Option* sizeOption = nullptr;
};

// Options every command has.
struct CommonWords {
  std::string maxMemory;
  CLI::Option* maxMemoryOption = nullptr;
};

void addCommonOptions(CLI::App& cmd, CommonWords& w) {
  w.maxMemoryOption = cmd.add_option(
      "--max-memory", w.maxMemory,
      "refuse (exit 2) a run that needs more memory than this, e.g. 2G (default: a quarter of "
      "physical memory)");
}

void applyCommonWords(const CommonWords& w) {
  if (w.maxMemoryOption->count() == 0) return;
  const std::uint64_t bytes = core::parseBytes(w.maxMemory);
  if (bytes == 0)
    throw core::InputError("--max-memory: expected a size such as 512M, 4G or 1.5GiB, got '" +
                           app::shortText(w.maxMemory) + "'");
  core::MemoryBudget::setLimit(bytes);
}

void addRenderOptions(CLI::App& cmd, app::RenderArgs& r, RenderWords& w) {
  cmd.add_option("--shader", r.options.shading, "gouraud | phong | flat")
      ->transform(app::enumTransformer(app::kShadingWords))
      ->default_str("phong");
  cmd.add_option("--terms", w.terms, "comma-separated subset of ambient,diffuse,specular")
      ->capture_default_str();
  cmd.add_option("--interp", r.options.interpolation, "perspective | affine")
      ->transform(app::enumTransformer(app::kInterpolationWords))
      ->default_str("perspective");
  cmd.add_option("--visibility", r.options.visibility, "zbuffer | painter")
      ->transform(app::enumTransformer(app::kVisibilityWords))
      ->default_str("zbuffer");
  cmd.add_option("--planes", r.options.planes,
                 "software attribute planes: llvmpipe (as GL) | precise (closer to the model)")
      ->transform(app::enumTransformer(app::kPlanesWords))
      ->default_str("llvmpipe");
  cmd.add_option("--coordinates", r.options.coordinates,
                 "origin of the float frame: world | eye | lookat (docs/accuracy-stability.md)")
      ->transform(app::enumTransformer(app::kCoordinatesWords))
      ->default_str("lookat");
  cmd.add_option("--glsl-pow", r.options.glslPow,
                 "pow in the GLSL model: builtin | accurate (docs/accuracy.md)")
      ->transform(app::enumTransformer(app::kGlslPowWords))
      ->default_str("builtin");
  cmd.add_option("--backend", r.backend, "GL driver: llvmpipe | softpipe")->capture_default_str();
  cmd.add_option("--threads", r.options.threads, "software threads (0: all cores)")
      ->check(CLI::Range(0, 1024));
  w.sizeOption = cmd.add_option("--size", w.size, "override the image size, WxH");
}

void applyRenderWords(app::RenderArgs& r, const RenderWords& w) {
  r.options.terms = app::parseTerms(w.terms);
  if (w.sizeOption->count() > 0) r.size = app::parseSize(w.size);  // "" is refused there
  if (r.backend != "llvmpipe" && r.backend != "softpipe")
    throw core::InputError("--backend: expected llvmpipe or softpipe, got '" +
                           app::shortText(r.backend) + "'");
}

// compare's second image: a file B, or with --scene a render (docs/cli.md). The render
// options only mean something with --scene, so without it they are refused, not ignored.
struct CompareReferenceWords {
  std::string scene;
  CLI::Option* sceneOption = nullptr;
  app::RenderArgs render;
  RenderWords words;
  std::vector<const CLI::Option*> renderOptions;  // --renderer and addRenderOptions' own
};

void addCompareReferenceOptions(CLI::App& cmd, CompareReferenceWords& w) {
  w.render.renderer = "gl";
  w.sceneOption = cmd.add_option(
      "--scene", w.scene,
      "render B from this scene file ('default': the built-in default scene) at A's size");
  const std::size_t before = cmd.get_options().size();
  cmd.add_option("--renderer", w.render.renderer, "with --scene: software | gl | oracle")
      ->capture_default_str();
  addRenderOptions(cmd, w.render, w.words);
  const auto all = cmd.get_options();
  w.renderOptions.assign(all.begin() + static_cast<std::ptrdiff_t>(before), all.end());
}

void applyCompareReferenceWords(CompareReferenceWords& w, app::CompareArgs& compare) {
  if (w.sceneOption->count() == 0) {
    for (const CLI::Option* option : w.renderOptions)
      if (option->count() > 0)
        throw core::InputError(option->get_name() +
                               ": a render option of compare --scene; expected --scene SCENE "
                               "with it");
    if (compare.b.empty())
      throw core::InputError("compare: expected two images A B, or A --scene SCENE");
    return;
  }
  if (!compare.b.empty())
    throw core::InputError("compare: expected a second image or --scene, not both (got '" +
                           app::shortText(compare.b) + "' and --scene)");
  if (w.scene.empty())
    throw core::InputError(
        "--scene: expected a scene file or 'default' (the built-in default scene), got ''");
  applyRenderWords(w.render, w.words);
  w.render.scene = w.scene == "default" ? "" : w.scene;
  compare.reference = w.render;
}

// A threshold is a finite number in [lo, hi]: NaN or an infinity would switch the
// check off without a word (every comparison with NaN is false).
CLI::Validator finiteIn(double lo, double hi, const std::string& range) {
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        char* end = nullptr;
        const double x = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(x) || x < lo ||
            x > hi)
          return "expected a finite number " + range + ", got '" + app::shortText(text) + "'";
        return {};
      },
      "NUMBER");
}

// A tolerance option accepts what the same field of a suite file accepts.
CLI::Validator finiteIn(const std::string& key) {
  const report::ToleranceRange& r = report::toleranceRange(key);
  return finiteIn(r.lo, r.hi, r.text);
}

// The tolerance options of compare and check, as given (unset: not given).
struct ToleranceWords {
  std::string preset;
  std::optional<double> fail, failpercent, hardfail, warn, warnpercent, badThreshold,
      positionThreshold, minPsnrDb, maxError, maxCoverageMismatch;
  std::optional<long> maxBadPixels;
  std::optional<int> positionRadius, edgeTolerancePx;
};

void addToleranceOptions(CLI::App& cmd, ToleranceWords& w) {
  cmd.add_option("--tolerance", w.preset,
                 "a preset of limits: exact | piglit | blender | deqp (docs/verdicts.md); the "
                 "options below override its fields")
      ->check(CLI::Validator(
          [](std::string& text) {
            const auto& names = report::presetNames();
            if (std::find(names.begin(), names.end(), text) != names.end()) return std::string();
            return "expected " + app::wordList(names) + ", got '" + app::shortText(text) + "'";
          },
          "PRESET"));
  cmd.add_option("--fail", w.fail,
                 "fail (exit 1) when more than --failpercent % of pixels are above this error")
      ->check(finiteIn("fail"));
  cmd.add_option("--failpercent", w.failpercent,
                 "the share of pixels allowed above --fail (default 0)")
      ->check(finiteIn("failpercent"));
  cmd.add_option("--hardfail", w.hardfail, "fail (exit 1) when any pixel's error is above this")
      ->check(finiteIn("hardfail"));
  cmd.add_option("--warn", w.warn,
                 "WARN (exit 0) when more than --warnpercent % of pixels are above this error")
      ->check(finiteIn("warn"));
  cmd.add_option("--warnpercent", w.warnpercent,
                 "the share of pixels allowed above --warn (default 0)")
      ->check(finiteIn("warnpercent"));
  cmd.add_option("--max-bad-pixels", w.maxBadPixels,
                 "fail (exit 1) when more pixels than this have an error above --bad-threshold")
      ->check(CLI::Range(0L, report::kMaxBadPixelsLimit));
  cmd.add_option("--bad-threshold", w.badThreshold,
                 "the error above which a pixel is bad (default 0)")
      ->check(finiteIn("bad_threshold"));
  cmd.add_option("--position-radius", w.positionRadius,
                 "fail (exit 1) when a pixel has no match within this many pixels in the other "
                 "image (dEQP)")
      ->check(CLI::Range(0, report::kMaxPositionRadius));
  cmd.add_option("--position-threshold", w.positionThreshold,
                 "the largest channel difference of a match (default 0)")
      ->check(finiteIn("position_threshold"));
  cmd.add_option("--min-psnr", w.minPsnrDb, "fail (exit 1) below this PSNR in dB")
      ->check(finiteIn("min_psnr_db"));
  cmd.add_option("--max-error", w.maxError, "fail (exit 1) above this max abs error")
      ->check(finiteIn("max_error"));
  cmd.add_option("--max-coverage-mismatch", w.maxCoverageMismatch,
                 "fail (exit 1) above this fraction of covered pixels with differing coverage")
      ->check(finiteIn("max_coverage_mismatch"));
  cmd.add_option("--edge-tolerance", w.edgeTolerancePx,
                 "exclude pixels within PX of a coverage edge from the thresholds")
      ->check(CLI::Range(0, static_cast<int>(report::toleranceRange("edge_tolerance_px").hi)));
}

// The preset (or the command's default tolerance without one), with every option given
// replacing its field.
report::Tolerance toleranceFrom(const ToleranceWords& w, const report::Tolerance& fallback) {
  report::Tolerance t = w.preset.empty() ? fallback : report::presetTolerance(w.preset);
  if (w.fail) t.fail = w.fail;
  if (w.failpercent) t.failpercent = *w.failpercent;
  if (w.hardfail) t.hardfail = w.hardfail;
  if (w.warn) t.warn = w.warn;
  if (w.warnpercent) t.warnpercent = *w.warnpercent;
  if (w.maxBadPixels) t.maxBadPixels = w.maxBadPixels;
  if (w.badThreshold) t.badThreshold = *w.badThreshold;
  if (w.positionRadius) t.positionRadius = w.positionRadius;
  if (w.positionThreshold) t.positionThreshold = *w.positionThreshold;
  if (w.minPsnrDb) t.minPsnrDb = w.minPsnrDb;
  if (w.maxError) t.maxError = w.maxError;
  if (w.maxCoverageMismatch) t.maxCoverageMismatch = w.maxCoverageMismatch;
  if (w.edgeTolerancePx) t.edgeTolerancePx = *w.edgeTolerancePx;
  return t;
}

// CLI11 says "A subcommand is required" for a mistyped command; say what was wrong.
bool knownCommand(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "phongdiff: expected a command: %s (see phongdiff --help)\n",
                 app::wordList(kCommands).c_str());
    return false;
  }
  const std::string first = argv[1];
  if (!first.empty() && first[0] == '-') return true;  // --help, or CLI11's own error
  for (const std::string& c : kCommands)
    if (first == c) return true;
  std::fprintf(stderr, "phongdiff: unknown command '%s' (expected %s; see phongdiff --help)\n",
               core::oneLine(app::shortText(first)).c_str(), app::wordList(kCommands).c_str());
  return false;
}

int run(int argc, char** argv) {
  CLI::App cli{
      "phongdiff: render a scene with a software Phong rasterizer and with GLSL on OSMesa, "
      "and compare the two pixel by pixel"};
  cli.require_subcommand(1);

  app::RenderArgs render;
  RenderWords renderWords;
  CommonWords renderCommon;
  auto* renderCmd = cli.add_subcommand("render", "render a scene to a PNG or EXR image");
  renderCmd->add_option("scene", render.scene, "scene file (default: the built-in default scene)");
  renderCmd->add_option("--renderer", render.renderer, "software | gl | oracle")
      ->capture_default_str();
  addRenderOptions(*renderCmd, render, renderWords);
  renderCmd->add_option("--repeat", render.repeat, "time N frames after a warm-up")
      ->check(CLI::Range(0, 100000));
  renderCmd->add_option("-o,--output", render.output, "output image (.png or .exr)")->required();
  addCommonOptions(*renderCmd, renderCommon);

  app::CompareArgs compare;
  CommonWords compareCommon;
  CompareReferenceWords compareReference;
  auto* compareCmd =
      cli.add_subcommand("compare", "compare two images, or an image with a render of a scene");
  compareCmd->add_option("a", compare.a, "first image (.exr or .png)")->required();
  compareCmd->add_option("b", compare.b, "second image (.exr or .png); omitted with --scene");
  addCompareReferenceOptions(*compareCmd, compareReference);
  compareCmd->add_option("--json", compare.json, "write the metrics as JSON");
  compareCmd->add_option("--heatmap", compare.heatmap, "write a difference heatmap PNG");
  compareCmd->add_option("--mask", compare.mask,
                         "image of the pixels to ignore (R > 0.5), the size of A");
  compareCmd
      ->add_option("--over-threshold", compare.overThreshold,
                   "count the pixels whose error is above T (default: half an 8-bit step)")
      ->check(finiteIn(0.0, 1e6, ">= 0"));
  compareCmd->add_flag("--ignore-aa", compare.ignoreAa,
                       "leave anti-aliased pixels (pixelmatch's test) out of the counts of "
                       "pixels above a threshold; they are counted apart and drawn yellow");
  ToleranceWords compareTolerance;
  addToleranceOptions(*compareCmd, compareTolerance);
  compareCmd->add_option(
      "--out", compare.outDir,
      "write the picture set and comparison.json into DIR (replaced as a whole)");
  app::PictureWords comparePictures;
  app::addPictureOptions(*compareCmd, comparePictures);
  addCommonOptions(*compareCmd, compareCommon);

  app::CheckArgs check;
  RenderWords checkWords;
  CommonWords checkCommon;
  ToleranceWords checkTolerance;
  auto* checkCmd = cli.add_subcommand("check", "render with software and GL, compare, report");
  checkCmd->add_option("scene", check.render.scene,
                       "scene file (default: the built-in default scene)");
  addRenderOptions(*checkCmd, check.render, checkWords);
  checkCmd->add_option("--repeat", check.render.repeat, "time N frames of each renderer")
      ->check(CLI::Range(0, 100000));
  checkCmd->add_option("--out", check.outDir, "output directory, replaced as a whole")
      ->capture_default_str();
  addToleranceOptions(*checkCmd, checkTolerance);
  app::PictureWords checkPictures;
  app::addPictureOptions(*checkCmd, checkPictures);
  addCommonOptions(*checkCmd, checkCommon);

  app::AccuracyArgs accuracy;
  RenderWords accuracyWords;
  CommonWords accuracyCommon;
  auto* accuracyCmd = cli.add_subcommand(
      "accuracy", "render scenes with software, oracle and GL; one table row per scene");
  accuracyCmd->add_option("scenes", accuracy.scenes, "scene files")->required();
  addRenderOptions(*accuracyCmd, accuracy.render, accuracyWords);
  accuracyCmd->add_option("--markdown", accuracy.markdown, "write the table (.md)");
  accuracyCmd->add_option("--json", accuracy.json, "write all metrics per scene (.json)");
  accuracyCmd->add_option("--bounds", accuracy.bounds,
                          "JSON of per-scene bounds; exit 1 when one is not met");
  addCommonOptions(*accuracyCmd, accuracyCommon);

  app::RegressArgs regress;
  CommonWords regressCommon;
  auto* regressCmd = cli.add_subcommand(
      "regress", "render a suite's cases, compare each with its golden; JUnit and results");
  regressCmd->add_option("suite", regress.suite, "suite file (.json, docs/regress.md)")->required();
  regressCmd->add_option("--out", regress.out, "output directory, replaced as a whole")
      ->capture_default_str();
  regressCmd->add_flag("--update", regress.update,
                       "rewrite the goldens of failing and new cases with this run's images");
  regressCmd->add_flag("--update-missing", regress.updateMissing,
                       "write the goldens that are absent, touch no other");
  regressCmd->add_option("--shard", regress.shard,
                         "run case k when k mod N = I (I/N, I from 0), for a CI matrix");
  regressCmd->add_option("--case", regress.caseName, "run only this case");
  addCommonOptions(*regressCmd, regressCommon);

  app::DiagnoseArgs diagnose;
  RenderWords diagnoseWords;
  CommonWords diagnoseCommon;
  std::string diagnoseScene;
  auto* diagnoseCmd = cli.add_subcommand(
      "diagnose", "which common implementation mistake explains your render of a scene");
  diagnoseCmd
      ->add_option("scene", diagnoseScene, "scene file ('default': the built-in default scene)")
      ->required();
  diagnoseCmd->add_option("image", diagnose.image, "your render (.png or .exr)")->required();
  addRenderOptions(*diagnoseCmd, diagnose.render, diagnoseWords);
  diagnoseCmd->add_option("--json", diagnose.json, "write the ranking as JSON");
  diagnoseCmd->add_option("--out", diagnose.outDir,
                          "write the residual's pictures and diagnosis.json into DIR (replaced "
                          "as a whole)");
  addCommonOptions(*diagnoseCmd, diagnoseCommon);
  app::ExplainArgs explain;
  RenderWords explainWords;
  CommonWords explainCommon;
  auto* explainCmd = cli.add_subcommand(
      "explain", "what software, GL and the oracle made of one pixel, term by term");
  explainCmd->add_option("scene", explain.render.scene,
                         "scene file (default: the built-in default scene)");
  explainCmd->add_option("--pixel", explain.pixel, "the pixel X,Y (row 0 at the top)")->required();
  addRenderOptions(*explainCmd, explain.render, explainWords);
  explainCmd->add_option("--image", explain.image,
                         "your render of the scene (.png or .exr): which renderer or term it "
                         "matches");
  explainCmd->add_option("--json", explain.json, "also write the explanation as JSON");
  addCommonOptions(*explainCmd, explainCommon);
  app::BenchArgs bench;
  std::string benchTerms = "ambient,diffuse,specular", benchSize;
  CommonWords benchCommon;
  auto* benchCmd = cli.add_subcommand(
      "bench", "frame time against error of every renderer, in one run (docs/performance.md)");
  benchCmd->add_option("scenes", bench.options.scenes, "scene files ('default': the built-in one)");
  benchCmd->add_option("--out", bench.out, "output directory, replaced as a whole")
      ->capture_default_str();
  benchCmd->add_option("--shaders", bench.shaders, "comma-separated shadings to measure")
      ->capture_default_str();
  benchCmd->add_option("--terms", benchTerms, "comma-separated subset of ambient,diffuse,specular")
      ->capture_default_str();
  auto* benchSizeOption = benchCmd->add_option("--size", benchSize, "override the image size, WxH");
  benchCmd->add_option("--frames", bench.options.frames, "timed frames per row")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  benchCmd->add_option("--warmup", bench.options.warmup, "untimed frames before them")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  benchCmd
      ->add_option("--threads", bench.options.threads,
                   "N of the N-thread rows and LP_NUM_THREADS (0: all cores)")
      ->check(CLI::Range(0, 256));
  benchCmd
      ->add_option("--row-seconds", bench.options.rowSeconds,
                   "a row stops timing after this many seconds once it has 3 frames")
      ->check(finiteIn(0.0, 1e6, ">= 0"))
      ->capture_default_str();
  benchCmd->add_flag("--quick", bench.options.quick, "the small matrix (CI and tests)");
  benchCmd->add_flag("--scaling", bench.options.scaling,
                     "add the sweeps: triangles 1k..1M and pixels 256^2..4096^2");
  benchCmd->add_option("--gl-timer", bench.glTimer,
                       "the independent GL timing program (default: bench/gl_frame_timer of the "
                       "build; 'none': no such row)");
  benchCmd->add_option("--plot-script", bench.plotScript, "scripts/plot-bench.py to draw with");
  addCommonOptions(*benchCmd, benchCommon);

  if (!knownCommand(argc, argv)) return core::kExitBadInput;
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "phongdiff: %s (see phongdiff --help)\n", core::oneLine(e.what()).c_str());
    return core::kExitBadInput;
  }

  if (*renderCmd) {
    applyCommonWords(renderCommon);
    applyRenderWords(render, renderWords);
    return app::runRender(render);
  }
  if (*compareCmd) {
    applyCommonWords(compareCommon);
    compare.tolerance = toleranceFrom(compareTolerance, {});  // without limits: only reports
    compare.pictures = app::applyPictureWords(comparePictures);
    applyCompareReferenceWords(compareReference, compare);
    return app::runCompare(compare);
  }
  if (*accuracyCmd) {
    applyCommonWords(accuracyCommon);
    applyRenderWords(accuracy.render, accuracyWords);
    return app::runAccuracy(accuracy);
  }
  if (*diagnoseCmd) {
    applyCommonWords(diagnoseCommon);
    applyRenderWords(diagnose.render, diagnoseWords);
    diagnose.render.scene = diagnoseScene == "default" ? "" : diagnoseScene;
    return app::runDiagnose(diagnose);
  }
  if (*explainCmd) {
    applyCommonWords(explainCommon);
    applyRenderWords(explain.render, explainWords);
    return app::runExplain(explain);
  }
  if (*benchCmd) {
    applyCommonWords(benchCommon);
    bench.options.terms = app::parseTerms(benchTerms);
    if (benchSizeOption->count() > 0) bench.options.size = app::parseSize(benchSize);
    return app::runBench(bench);
  }
  if (*regressCmd) {
    applyCommonWords(regressCommon);
    return app::runRegress(regress, argv[0]);
  }
  applyCommonWords(checkCommon);
  applyRenderWords(check.render, checkWords);
  report::Tolerance checkDefault;
  checkDefault.minPsnrDb = 50.0;
  checkDefault.maxCoverageMismatch = 0.001;
  check.tolerance = toleranceFrom(checkTolerance, checkDefault);
  check.pictures = app::applyPictureWords(checkPictures);
  return app::runCheck(check);
}

}  // namespace

int main(int argc, char** argv) {
  // First, before any thread exists: an interrupted run removes its temporary outputs.
  core::CleanupOnSignal::install();
  try {
    return run(argc, argv);
  } catch (...) {
    return app::reportCurrentException();
  }
}
