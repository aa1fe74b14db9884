#include "CheckCommand.hpp"

#include <cstdio>
#include <vector>

#include <nlohmann/json.hpp>

#include "ExplainCommandLine.hpp"
#include "RunMemory.hpp"
#include "TimedRender.hpp"
#include "VerdictPrint.hpp"
#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/ComparisonSummary.hpp"
#include "phongdiff/compare/FlipPictures.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/compare/SignedHeatmap.hpp"
#include "phongdiff/compare/Triptych.hpp"
#include "phongdiff/core/AtomicFile.hpp"
#include "phongdiff/core/OutputDirectory.hpp"
#include "phongdiff/core/TextFormat.hpp"
#include "phongdiff/renderers/RendererFactory.hpp"
#include "phongdiff/report/CheckJson.hpp"
#include "phongdiff/report/HtmlReport.hpp"
#include "phongdiff/report/Provenance.hpp"
#include "phongdiff/report/TermsFigure.hpp"
#include "phongdiff/scene/ImageSize.hpp"

namespace phongdiff::app {

CLI::App& CheckCommand::addTo(CLI::App& cli) {
  CLI::App& cmd = *cli.add_subcommand("check", "render with software and GL, compare, report");
  cmd.add_option("scene", args_.render.scene, "scene file (default: the built-in default scene)");
  render_.addTo(cmd, args_.render);
  cmd.add_option("--repeat", args_.render.repeat, "time N frames of each renderer")
      ->check(CLI::Range(0, 100000));
  cmd.add_option("--out", args_.outDir, "output directory, replaced as a whole")
      ->capture_default_str();
  tolerance_.addTo(cmd);
  cmd.add_flag("--terms-grid", args_.termsGrid,
               "also terms.png (ambient, diffuse, specular, all x gouraud, phong: software, GL, "
               "heatmap) and terms.json");
  pictures_.addTo(cmd);
  flip_.addTo(cmd, false);
  memory_.addTo(cmd);
  return cmd;
}

int CheckCommand::run() {
  memory_.apply();
  render_.apply(args_.render);
  args_.tolerance = tolerance_.tolerance(report::Tolerance::checkDefault());
  args_.pictures = pictures_.options();
  args_.flip = flip_.args(args_.tolerance.needsFlip()).options;
  return runCheck(args_);
}

namespace {

using scene::RendererKind;

// The names check writes into its output directory (an earlier set may be replaced).
const std::vector<std::string> kCheckOutputs = {
    "software.exr", "software.png", "gl.exr",       "gl.png",      "oracle.exr",
    "heatmap.png",  "summary.png",  "metrics.json", "report.html", "signed.png",
    "flip.png",     "terms.png",    "terms.json"};

// The three renders and their comparisons.
struct CheckRun {
  TimedRender software, gl, oracle;
  compare::Comparison comparison;     // software against GL
  compare::Metrics softwareVs, glVs;  // each against the oracle, without SSIM
};

// The renderers run one after the other; their three images stay for the comparison.
CheckRun renderAndCompare(const scene::Scene& s, const CheckArgs& args) {
  requireThreeRendererRun(s, "check", false);
  if (args.termsGrid) requireTermsFigureRun(s, args.pictures);
  CheckRun run;
  run.software = renderWith(RendererKind::Software, s, args.render);
  run.gl = renderWith(RendererKind::Gl, s, args.render);
  std::optional<compare::FlipRequest> flip;
  if (args.flip)  // the GL image is ꟻLIP's reference; both renders are linear
    flip = compare::FlipRequest{*args.flip,
                                compare::FlipReference::B,
                                compare::PixelEncoding::Linear,
                                compare::PixelEncoding::Linear,
                                "the software image",
                                "the GL image"};
  run.comparison =
      compare::compare(run.software.image, run.gl.image,
                       {.edgeTolerancePx = args.tolerance.edgeTolerancePx, .flip = flip});
  // Ground truth for the model: which of the two is closer to it.
  run.oracle = renderWith(RendererKind::Oracle, s, args.render);
  // Only the figures against the oracle are printed: no SSIM.
  run.softwareVs = compare::compare(run.software.image, run.oracle.image, {.ssim = false}).metrics;
  run.glVs = compare::compare(run.gl.image, run.oracle.image, {.ssim = false}).metrics;
  return run;
}

std::string glLabel(const CheckArgs& args) {
  return "GL (" + args.render.backend + ")";
}

void writePictures(core::OutputDirectory& out, const CheckRun& run, const CheckArgs& args) {
  const auto image = [&out](const char* name, const core::Image& im) {
    out.write(name, [&im](const std::string& path) { compare::writeImage(path, im); });
  };
  image("software.exr", run.software.image);
  image("software.png", run.software.image);
  image("gl.exr", run.gl.image);
  image("gl.png", run.gl.image);
  image("oracle.exr", run.oracle.image);
  const compare::ErrorMap& errors = run.comparison.errors;
  out.write("heatmap.png",
            [&](const std::string& path) { compare::writeHeatmap(path, errors, args.pictures); });
  out.write("signed.png", [&](const std::string& path) {
    compare::writeSignedHeatmap(path, errors, args.pictures, {"software", "GL"});
  });
  out.write("summary.png", [&](const std::string& path) {
    compare::writeTriptych(path, run.software.image, run.gl.image, errors,
                           {"software", glLabel(args), "|software - GL|"}, args.pictures);
  });
  if (run.comparison.flip)
    out.write("flip.png", [&](const std::string& path) {
      compare::writeFlipMap(path, *run.comparison.flip, *run.comparison.metrics.flip,
                            args.pictures);
    });
}

// "48.21 dB (max 0.0123)", or "equal".
std::string vsOracleText(const compare::Metrics& m) {
  if (!m.all.psnrDb) return "equal";
  return core::formatText("%.2f dB (max %.3g)", *m.all.psnrDb, m.all.maxAbsError);
}

void printRun(const scene::Scene& s, const CheckRun& run, const CheckArgs& args) {
  std::printf("phongdiff check: %s, %s shading, %dx%d, near %.6g far %.6g\n", s.name.c_str(),
              scene::shadingName(args.render.options.shading), s.image.width, s.image.height,
              s.camera.near, s.camera.far);
  for (const std::string& l : s.imported.describe()) std::printf("  model: %s\n", l.c_str());
  const auto line = [](const char* name, const TimedRender& r) {
    std::printf("  %-9s %-60s %s\n", name, r.description.c_str(), r.times.summary().c_str());
  };
  line("software", run.software);
  line("gl", run.gl);
  line("oracle", run.oracle);
  printSummary(run.comparison);
  if (const auto worst = compare::worstShadingPixel(run.comparison))
    std::printf(
        "  %s\n",
        compare::explainLine(*worst, explainCommand(args.render, worst->x, worst->y)).c_str());
  std::printf("  vs the exact model (oracle): software %s, GL %s\n",
              vsOracleText(run.softwareVs).c_str(), vsOracleText(run.glVs).c_str());
}

report::RendererRun rendererRun(const TimedRender& r) {
  return {r.description, r.times.median(), r.times.min(), r.times.ms.size(), r.provenance};
}

nlohmann::json metricsJson(const scene::Scene& s, const CheckRun& run, const CheckArgs& args,
                           const report::Verdict& v) {
  report::CheckRecord record;
  record.scene = &s;
  record.shading = args.render.options.shading;
  record.software = rendererRun(run.software);
  record.gl = rendererRun(run.gl);
  record.oracle = rendererRun(run.oracle);
  record.metrics = run.comparison.metrics;
  record.softwareVsOracle = run.softwareVs.all;
  record.glVsOracle = run.glVs.all;
  record.tolerance = args.tolerance;
  record.verdict = v;
  nlohmann::json j = report::checkJson(record);
  // What the mesh files held that is not drawn as it stands (docs/scene.md, "Polygons").
  if (const scene::ImportSummary& m = s.imported; !m.empty())
    j["scene"]["imported"] = {{"polygons_triangulated", m.polygons},
                              {"non_planar", m.nonPlanar},
                              {"fanned_not_simple", m.fallbacks},
                              {"degenerate_dropped", m.degenerate},
                              {"points_ignored", m.points},
                              {"lines_ignored", m.lines},
                              {"notes", m.notes}};
  return j;
}

// Last: the report looks up the pictures written before it (docs/report.md).
void writeReport(core::OutputDirectory& out, const scene::Scene& s, const CheckRun& run,
                 const CheckArgs& args, const report::Verdict& v) {
  out.write("report.html", [&](const std::string& path) {
    const std::string caseName = s.name + ", " + scene::shadingName(args.render.options.shading) +
                                 " shading, " + core::sizeText(s.image.width, s.image.height);
    report::CaseResult result =
        report::caseResultFrom(caseName, run.comparison.metrics, v, args.tolerance,
                               {"software.png", "gl.png", "heatmap.png", "signed.png", "software",
                                glLabel(args), run.comparison.flip ? "flip.png" : ""});
    result.provenance = {
        "software: " + run.software.description,
        glLabel(args) + ": " + report::madeByText(run.gl.description, run.gl.provenance)};
    report::writeHtmlReport(path, "phongdiff check: " + s.name, {result});
  });
}

}  // namespace

int runCheck(const CheckArgs& args) {
  core::OutputDirectory out(args.outDir, kCheckOutputs);
  const scene::Scene s = loadFor(args.render);
  (void)compare::heatmapLayout(s.image.width, s.image.height, args.pictures);  // --crop, --zoom
  const CheckRun run = renderAndCompare(s, args);
  writePictures(out, run, args);
  if (args.termsGrid) {
    const auto make = [&args](scene::RendererKind kind, const std::string& backend) {
      return renderers::makeRenderer(kind, backend, args.render.gl);
    };
    report::writeTermsFigure(s, args.render.options, args.render.backend, make, args.pictures, out);
  }
  printRun(s, run, args);
  const report::Verdict v =
      report::judge(run.comparison, run.software.image, run.gl.image, args.tolerance);
  const int code = printVerdict(v);
  const nlohmann::json j = metricsJson(s, run, args, v);
  out.write("metrics.json",
            [&j](const std::string& path) { core::writeTextFileAtomic(path, j.dump(2) + "\n"); });
  writeReport(out, s, run, args, v);
  out.commit();
  std::printf("  %s -> %s\n", report::outcomeName(v.outcome), args.outDir.c_str());
  return code;
}

}  // namespace phongdiff::app
