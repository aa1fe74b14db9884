#include "Commands.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <future>
#include <optional>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "ExplainCommand.hpp"
#include "FrameTimer.hpp"
#include "OptionParsing.hpp"
#include "ReferenceRender.hpp"
#include "RendererFactory.hpp"
#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/ComparisonInputs.hpp"
#include "phongdiff/compare/ComparisonMemory.hpp"
#include "phongdiff/compare/ComparisonPictures.hpp"
#include "phongdiff/compare/ComparisonSummary.hpp"
#include "phongdiff/compare/Heatmap.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/compare/Metrics.hpp"
#include "phongdiff/compare/NonFinite.hpp"
#include "phongdiff/compare/SignedHeatmap.hpp"
#include "phongdiff/compare/Triptych.hpp"
#include "phongdiff/core/AtomicFile.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/core/OutputDirectory.hpp"
#include "phongdiff/core/TextFormat.hpp"
#include "phongdiff/report/CompareReport.hpp"
#include "phongdiff/report/HtmlReport.hpp"
#include "phongdiff/report/Verdict.hpp"
#include "phongdiff/scene/ImageSize.hpp"
#include "phongdiff/scene/SceneLoader.hpp"

namespace phongdiff::app {

namespace {

scene::Scene loadFor(const RenderArgs& args) {
  scene::Scene s = args.scene.empty() ? scene::defaultScene() : scene::loadScene(args.scene);
  if (args.size) scene::setImageSize(s, args.size->first, args.size->second);
  return s;
}

struct TimedRender {
  core::Image image;
  FrameTimes times;
  std::string description;
};

TimedRender renderTimed(scene::Renderer& r, const scene::Scene& s, const RenderArgs& args) {
  r.prepare(s, args.options);
  TimedRender out;
  out.times = timeFrames(args.repeat, [&] { r.renderInto(out.image); });
  out.description = r.description();
  return out;
}

// Renders with a renderer that lives only as long as this call, so that its buffers
// are freed before the next renderer starts.
TimedRender renderWith(const std::string& name, const scene::Scene& s, const RenderArgs& args) {
  auto renderer = makeRenderer(name, args.backend);
  return renderTimed(*renderer, s, args);
}

std::string sizeText(const scene::Scene& s) {
  return core::sizeText(s.image.width, s.image.height);
}

// compare --out's figures, with the verdict (the same JSON as --json).
constexpr const char* kComparisonJson = "comparison.json";

// The names check writes into its output directory (an earlier set may be replaced).
const std::vector<std::string> kCheckOutputs = {
    "software.exr", "software.png", "gl.exr",       "gl.png",      "oracle.exr",
    "heatmap.png",  "summary.png",  "metrics.json", "report.html", "signed.png"};

void printSummary(const compare::Comparison& c) {
  for (const std::string& line : compare::summaryLines(c)) std::printf("  %s\n", line.c_str());
}

// Prints the verdict's lines; the exit code is the verdict's.
int printVerdict(const report::Verdict& v) {
  for (const std::string& line : v.summaryLines()) std::printf("%s\n", line.c_str());
  return v.exitCode();
}

}  // namespace

int runRender(const RenderArgs& args) {
  checkImageOutputPath(args.output);
  const scene::Scene s = loadFor(args);
  auto renderer = makeRenderer(args.renderer, args.backend);
  core::MemoryBudget::require(
      rendererMemoryNeed(args.renderer, s) + compare::imageWriteNeed(s.image.width, s.image.height),
      "a " + sizeText(s) + " render of " + std::to_string(s.triangleCount()) + " triangles (" +
          args.renderer + ")");
  const TimedRender r = renderTimed(*renderer, s, args);
  // The loader accepts only scenes every renderer carries finitely: a non-finite pixel
  // is a bug of ours, never written out as a result.
  if (const long bad = compare::countNonFinitePixels(r.image); bad > 0)
    throw std::logic_error(r.description + " wrote " + std::to_string(bad) +
                           " non-finite pixels for a scene the loader accepted");
  if (args.repeat > 0) std::fprintf(stderr, "%s\n", r.times.summary().c_str());
  compare::writeImage(args.output, r.image);
  return 0;
}

namespace {

// Captions of A and B: their file names, or the paths as given when the names agree.
std::array<std::string, 2> pictureLabels(const std::string& a, const std::string& b) {
  const std::string na = std::filesystem::path(a).filename().string();
  const std::string nb = std::filesystem::path(b).filename().string();
  if (na == nb || na.empty() || nb.empty()) return {a, b};
  return {na, nb};
}

}  // namespace

int runCompare(const CompareArgs& args) {
  if (!args.heatmap.empty()) checkOutputFile(args.heatmap, {".png"});
  if (!args.json.empty()) checkOutputFile(args.json, {".json"});
  const std::string sceneFile = args.reference ? args.reference->scene : "";
  for (const std::string& out : {args.heatmap, args.json})
    if (!out.empty()) checkNotAnInput(out, {args.a, args.b, sceneFile, args.mask});
  std::optional<core::OutputDirectory> outDir;
  if (!args.outDir.empty()) {
    // The set replaces the directory: it must not take an input with it.
    std::vector<std::string> names = compare::comparisonPictureNames();
    names.insert(names.end(), {kComparisonJson, report::kReportName});
    for (const std::string& name : names)
      checkNotAnInput((std::filesystem::path(args.outDir) / name).string(),
                      {args.a, args.b, sceneFile});
    outDir.emplace(args.outDir, names);
  }
  // Two files are read at the same time, as bytes when they are 8-bit PNGs and nothing below
  // needs their floats. A reference is rendered after A, at A's size.
  compare::ComparisonInputs in;
  if (args.reference) {
    in.a = compare::readImage(args.a);
    in.b = renderReference(*args.reference, in.a.width, in.a.height, args.a);
  } else {
    in = compare::readComparisonInputs(args.a, args.b,
                                       outDir || report::judgeReadsPixels(args.tolerance));
  }
  core::Image& a = in.a;
  core::Image& b = in.b;
  const std::string bName = args.reference ? referenceName(*args.reference) : args.b;
  core::MemoryBudget::require(compare::imageNeed(a.width, a.height) +
                                  compare::imageNeed(b.width, b.height) +
                                  compare::comparisonNeed(a.width, a.height),
                              "comparing two " + core::sizeText(a.width, a.height) + " images");
  // A crop outside the image is refused before any output is written.
  if (!args.heatmap.empty() || outDir)
    (void)compare::heatmapLayout(a.width, a.height, args.pictures);
  std::optional<core::Image> mask;
  if (!args.mask.empty()) mask = compare::readImage(args.mask);
  const compare::Comparison c = in.compareWith({.edgeTolerancePx = args.tolerance.edgeTolerancePx,
                                                .overThreshold = args.overThreshold,
                                                .mask = mask ? &*mask : nullptr,
                                                .ignoreAa = args.ignoreAa});
  in.bytesA.reset();
  in.bytesB.reset();
  std::printf("phongdiff compare: %s vs %s (%dx%d)\n", args.a.c_str(), bName.c_str(), a.width,
              a.height);
  printSummary(c);
  const auto worst = compare::worstShadingPixel(c);
  if (args.reference && worst) {  // without a scene there is nothing to explain
    RenderArgs at = *args.reference;
    at.size = std::pair{a.width, a.height};
    std::printf(
        "  %s\n",
        compare::explainLine(*worst, explainCommand(at, worst->x, worst->y, args.a)).c_str());
  }
  const report::Verdict v = report::judge(c, a, b, args.tolerance);
  const int code = printVerdict(v);
  nlohmann::json j = c.toJson();
  j["tolerance"] = args.tolerance.toJson();
  j["verdict"] = v.toJson();
  j["pass"] = code == 0;
  if (args.reference)  // what B is: compare rendered it
    j["reference"] = {{"scene", args.reference->scene.empty() ? "default" : args.reference->scene},
                      {"renderer", args.reference->renderer},
                      {"shading", shadingName(args.reference->options.shading)}};
  if (!args.json.empty()) core::writeTextFileAtomic(args.json, j.dump(2) + "\n");
  // Without --out the images are done with: the heatmap's picture takes their memory, which
  // costs less than fresh memory (docs/compare-speed.md).
  if (!outDir) a = b = core::Image{};
  if (!args.heatmap.empty()) compare::writeHeatmap(args.heatmap, c.errors, args.pictures);
  if (outDir) {
    const auto labels = pictureLabels(args.a, bName);
    compare::writeComparisonPictures(*outDir, a, b, c, {args.pictures, labels});
    outDir->write(kComparisonJson, [&j](const std::string& path) {
      core::writeTextFileAtomic(path, j.dump(2) + "\n");
    });
    report::writeCompareReport(*outDir, "compare: " + args.a + " vs " + bName,
                               labels[0] + " vs " + labels[1], c, v, args.tolerance, labels[0],
                               labels[1]);
    outDir->commit();
  }
  return code;
}

int runCheck(const CheckArgs& args) {
  core::OutputDirectory out(args.outDir, kCheckOutputs);
  const scene::Scene s = loadFor(args.render);
  (void)compare::heatmapLayout(s.image.width, s.image.height, args.pictures);  // --crop, --zoom
  // The renderers run one after the other; their three images stay for the comparison.
  requireThreeRendererRun(s, "check", false);
  const TimedRender sw = renderWith("software", s, args.render);
  const TimedRender ref = renderWith("gl", s, args.render);
  const compare::Comparison c =
      compare::compare(sw.image, ref.image, {.edgeTolerancePx = args.tolerance.edgeTolerancePx});
  const compare::Metrics& m = c.metrics;
  // Ground truth for the model: which of the two is closer to it.
  const TimedRender exact = renderWith("oracle", s, args.render);
  // Only the figures against the oracle are printed: no SSIM.
  const compare::Metrics swExact = compare::compare(sw.image, exact.image, {.ssim = false}).metrics;
  const compare::Metrics glExact =
      compare::compare(ref.image, exact.image, {.ssim = false}).metrics;

  const auto image = [&out](const char* name, const core::Image& im) {
    out.write(name, [&im](const std::string& path) { compare::writeImage(path, im); });
  };
  image("software.exr", sw.image);
  image("software.png", sw.image);
  image("gl.exr", ref.image);
  image("gl.png", ref.image);
  image("oracle.exr", exact.image);
  const compare::ErrorMap& errors = c.errors;
  out.write("heatmap.png",
            [&](const std::string& path) { compare::writeHeatmap(path, errors, args.pictures); });
  out.write("signed.png", [&](const std::string& path) {
    compare::writeSignedHeatmap(path, errors, args.pictures, {"software", "GL"});
  });
  out.write("summary.png", [&](const std::string& path) {
    compare::writeTriptych(path, sw.image, ref.image, errors,
                           {"software", "GL (" + args.render.backend + ")", "|software - GL|"},
                           args.pictures);
  });

  std::printf("phongdiff check: %s, %s shading, %dx%d, near %.6g far %.6g\n", s.name.c_str(),
              shadingName(args.render.options.shading), s.image.width, s.image.height,
              s.camera.near, s.camera.far);
  std::printf("  software  %-60s %s\n", sw.description.c_str(), sw.times.summary().c_str());
  std::printf("  gl        %-60s %s\n", ref.description.c_str(), ref.times.summary().c_str());
  std::printf("  oracle    %-60s %s\n", exact.description.c_str(), exact.times.summary().c_str());
  printSummary(c);
  if (const auto worst = compare::worstShadingPixel(c))
    std::printf(
        "  %s\n",
        compare::explainLine(*worst, explainCommand(args.render, worst->x, worst->y)).c_str());
  const auto vsExact = [](const compare::Metrics& e) {
    char buf[64];
    if (!e.all.psnrDb) return std::string("equal");
    std::snprintf(buf, sizeof buf, "%.2f dB (max %.3g)", *e.all.psnrDb, e.all.maxAbsError);
    return std::string(buf);
  };
  std::printf("  vs the exact model (oracle): software %s, GL %s\n", vsExact(swExact).c_str(),
              vsExact(glExact).c_str());
  const report::Verdict v = report::judge(c, sw.image, ref.image, args.tolerance);
  const int code = printVerdict(v);

  nlohmann::json j;
  j["scene"] = {
      {"name", s.name},           {"file", s.sourcePath},           {"width", s.image.width},
      {"height", s.image.height}, {"triangles", s.triangleCount()}, {"near", s.camera.near},
      {"far", s.camera.far}};
  j["shading"] = shadingName(args.render.options.shading);
  const auto rendererJson = [](const TimedRender& r) {
    return nlohmann::json{{"description", r.description},
                          {"frame_ms_median", r.times.median()},
                          {"frame_ms_min", r.times.min()},
                          {"frames", r.times.ms.size()}};
  };
  j["renderers"] = {
      {"software", rendererJson(sw)}, {"gl", rendererJson(ref)}, {"oracle", rendererJson(exact)}};
  j["metrics"] = m.toJson();
  j["vs_oracle"] = {{"software", swExact.all.toJson()}, {"gl", glExact.all.toJson()}};
  j["tolerance"] = args.tolerance.toJson();
  j["verdict"] = v.toJson();
  j["pass"] = code == 0;
  out.write("metrics.json",
            [&j](const std::string& path) { core::writeTextFileAtomic(path, j.dump(2) + "\n"); });
  // Last: the report looks up the pictures above (docs/report.md); its verdict is v.
  out.write("report.html", [&](const std::string& path) {
    const std::string gl = "GL (" + args.render.backend + ")";
    report::writeHtmlReport(
        path, "phongdiff check: " + s.name,
        {report::caseResultFrom(
            s.name + ", " + shadingName(args.render.options.shading) + " shading, " + sizeText(s),
            c.toJson(), v, args.tolerance,
            {"software.png", "gl.png", "heatmap.png", "signed.png", "software", gl})});
  });
  out.commit();
  std::printf("  %s -> %s\n", report::outcomeName(v.outcome), args.outDir.c_str());
  return code;
}

}  // namespace phongdiff::app
