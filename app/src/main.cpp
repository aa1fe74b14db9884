// phongdiff: the command line of SPEC §7. Parses, dispatches, and maps failures
// onto exit codes; the work is in the libraries and Commands.cpp.
#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "AccuracyCommand.hpp"
#include "Commands.hpp"
#include "OptionParsing.hpp"
#include "phongdiff/gl_reference/GlRenderer.hpp"
#include "phongdiff/scene/InputError.hpp"

namespace {

using namespace phongdiff;

constexpr int kExitBadInput = 2;
constexpr int kExitRendererUnavailable = 3;  // no GL context: the machine, not the input

struct RenderWords {
  std::string shader = "phong", terms = "ambient,diffuse,specular", interp = "perspective",
              visibility = "zbuffer", planes = "llvmpipe", coordinates = "lookat",
              glslPow = "builtin", size;
};

void addRenderOptions(CLI::App& cmd, app::RenderArgs& r, RenderWords& w) {
  cmd.add_option("--shader", w.shader, "gouraud | phong | flat")->capture_default_str();
  cmd.add_option("--terms", w.terms, "comma-separated subset of ambient,diffuse,specular")
      ->capture_default_str();
  cmd.add_option("--interp", w.interp, "perspective | affine")->capture_default_str();
  cmd.add_option("--visibility", w.visibility, "zbuffer | painter")->capture_default_str();
  cmd.add_option("--planes", w.planes,
                 "software attribute planes: llvmpipe (as GL) | precise (closer to the model)")
      ->capture_default_str();
  cmd.add_option("--coordinates", w.coordinates,
                 "origin of the float frame: world | eye | lookat (docs/accuracy-stability.md)")
      ->capture_default_str();
  cmd.add_option("--glsl-pow", w.glslPow,
                 "pow in the GLSL model: builtin | accurate (docs/accuracy.md)")
      ->capture_default_str();
  cmd.add_option("--backend", r.backend, "GL driver: llvmpipe | softpipe")->capture_default_str();
  cmd.add_option("--threads", r.options.threads, "software threads (0: all cores)")
      ->check(CLI::Range(0, 1024));
  cmd.add_option("--size", w.size, "override the image size, WxH");
}

void applyRenderWords(app::RenderArgs& r, const RenderWords& w) {
  r.options.shading = app::parseShading(w.shader);
  r.options.terms = app::parseTerms(w.terms);
  r.options.interpolation = app::parseInterpolation(w.interp);
  r.options.visibility = app::parseVisibility(w.visibility);
  r.options.planes = app::parsePlanes(w.planes);
  r.options.coordinates = app::parseCoordinates(w.coordinates);
  r.options.glslPow = app::parseGlslPow(w.glslPow);
  if (!w.size.empty()) r.size = app::parseSize(w.size);
  if (r.backend != "llvmpipe" && r.backend != "softpipe")
    throw scene::InputError("--backend: expected llvmpipe or softpipe, got '" + r.backend + "'");
}

void addThresholds(CLI::App& cmd, app::Thresholds& t) {
  cmd.add_option("--min-psnr", t.minPsnrDb, "fail (exit 1) below this PSNR in dB");
  cmd.add_option("--max-error", t.maxError, "fail (exit 1) above this max abs error")
      ->check(CLI::NonNegativeNumber);
  cmd.add_option("--max-coverage-mismatch", t.maxCoverageMismatch,
                 "fail (exit 1) above this fraction of covered pixels with differing coverage")
      ->check(CLI::Range(0.0, 1.0));
  cmd.add_option("--edge-tolerance", t.edgeTolerancePx,
                 "exclude pixels within PX of a coverage edge from the thresholds")
      ->check(CLI::Range(0, 64));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{
      "phongdiff: render a scene with a software Phong rasterizer and with GLSL on OSMesa, "
      "and compare the two pixel by pixel"};
  cli.require_subcommand(1);

  app::RenderArgs render;
  RenderWords renderWords;
  auto* renderCmd = cli.add_subcommand("render", "render a scene to a PNG or EXR image");
  renderCmd->add_option("scene", render.scene, "scene file (default: the built-in default scene)");
  renderCmd->add_option("--renderer", render.renderer, "software | gl | oracle")
      ->capture_default_str();
  addRenderOptions(*renderCmd, render, renderWords);
  renderCmd->add_option("--repeat", render.repeat, "time N frames after a warm-up")
      ->check(CLI::Range(0, 100000));
  renderCmd->add_option("-o,--output", render.output, "output image (.png or .exr)")->required();

  app::CompareArgs compare;
  auto* compareCmd = cli.add_subcommand("compare", "compare two images");
  compareCmd->add_option("a", compare.a, "first image (.exr or .png)")->required();
  compareCmd->add_option("b", compare.b, "second image (.exr or .png)")->required();
  compareCmd->add_option("--json", compare.json, "write the metrics as JSON");
  compareCmd->add_option("--heatmap", compare.heatmap, "write a difference heatmap PNG");
  addThresholds(*compareCmd, compare.thresholds);

  app::CheckArgs check;
  RenderWords checkWords;
  check.thresholds.minPsnrDb = 50.0;
  check.thresholds.maxCoverageMismatch = 0.001;
  auto* checkCmd = cli.add_subcommand("check", "render with software and GL, compare, report");
  checkCmd->add_option("scene", check.render.scene,
                       "scene file (default: the built-in default scene)");
  addRenderOptions(*checkCmd, check.render, checkWords);
  checkCmd->add_option("--repeat", check.render.repeat, "time N frames of each renderer")
      ->check(CLI::Range(0, 100000));
  checkCmd->add_option("--out", check.outDir, "output directory")->capture_default_str();
  addThresholds(*checkCmd, check.thresholds);

  app::AccuracyArgs accuracy;
  RenderWords accuracyWords;
  auto* accuracyCmd = cli.add_subcommand(
      "accuracy", "render scenes with software, oracle and GL; one table row per scene");
  accuracyCmd->add_option("scenes", accuracy.scenes, "scene files")->required();
  addRenderOptions(*accuracyCmd, accuracy.render, accuracyWords);
  accuracyCmd->add_option("--markdown", accuracy.markdown, "write the table (.md)");
  accuracyCmd->add_option("--json", accuracy.json, "write all metrics per scene (.json)");
  accuracyCmd->add_option("--bounds", accuracy.bounds,
                          "JSON of per-scene bounds; exit 1 when one is not met");

  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "phongdiff: %s (see phongdiff --help)\n", e.what());
    return kExitBadInput;
  }

  try {
    if (*renderCmd) {
      applyRenderWords(render, renderWords);
      return app::runRender(render);
    }
    if (*compareCmd) return app::runCompare(compare);
    if (*accuracyCmd) {
      applyRenderWords(accuracy.render, accuracyWords);
      return app::runAccuracy(accuracy);
    }
    applyRenderWords(check.render, checkWords);
    return app::runCheck(check);
  } catch (const scene::InputError& e) {
    std::fprintf(stderr, "phongdiff: %s\n", e.what());
    return kExitBadInput;
  } catch (const gl_reference::GlError& e) {
    std::fprintf(stderr, "phongdiff: GL reference unavailable: %s\n", e.what());
    return kExitRendererUnavailable;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "phongdiff: internal error: %s\n", e.what());
    return kExitRendererUnavailable;
  }
}
