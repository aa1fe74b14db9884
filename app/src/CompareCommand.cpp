#include "CompareCommand.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "ExplainCommandLine.hpp"
#include "OptionParsing.hpp"
#include "OutputChecks.hpp"
#include "ReferenceRender.hpp"
#include "VerdictPrint.hpp"
#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/ComparisonInputs.hpp"
#include "phongdiff/compare/ComparisonMemory.hpp"
#include "phongdiff/compare/ComparisonPictures.hpp"
#include "phongdiff/compare/ComparisonSummary.hpp"
#include "phongdiff/compare/Flip.hpp"
#include "phongdiff/compare/FlipPictures.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/compare/PixelEncoding.hpp"
#include "phongdiff/core/AtomicFile.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/core/OutputDirectory.hpp"
#include "phongdiff/core/TextFormat.hpp"
#include "phongdiff/report/CompareReport.hpp"
#include "phongdiff/report/ComparisonJson.hpp"
#include "phongdiff/report/Provenance.hpp"
#include "phongdiff/scene/ImageSize.hpp"

namespace phongdiff::app {

CLI::App& CompareCommand::addTo(CLI::App& cli) {
  CLI::App& cmd =
      *cli.add_subcommand("compare", "compare two images, or an image with a render of a scene");
  cmd.add_option("a", args_.a, "first image (.exr or .png)")->required();
  cmd.add_option("b", args_.b, "second image (.exr or .png); omitted with --scene");
  reference_.addTo(cmd);
  cmd.add_option("--json", args_.json, "write the metrics as JSON");
  cmd.add_option("--heatmap", args_.heatmap, "write a difference heatmap PNG");
  cmd.add_option("--mask", args_.mask, "image of the pixels to ignore (R > 0.5), the size of A");
  cmd.add_option("--over-threshold", args_.overThreshold,
                 "count the pixels whose error is above T (default: half an 8-bit step)")
      ->check(finiteNumber(0.0, 1e6, ">= 0"));
  cmd.add_flag("--ignore-aa", args_.ignoreAa,
               "leave anti-aliased pixels (pixelmatch's test) out of the counts of "
               "pixels above a threshold; they are counted apart and drawn yellow");
  tolerance_.addTo(cmd);
  cmd.add_option("--out", args_.outDir,
                 "write the picture set and comparison.json into DIR (replaced as a whole)");
  pictures_.addTo(cmd);
  flip_.addTo(cmd, true);
  memory_.addTo(cmd);
  return cmd;
}

int CompareCommand::run() {
  memory_.apply();
  args_.tolerance = tolerance_.tolerance({});  // without limits: only reports
  args_.pictures = pictures_.options();
  args_.flip = flip_.args(args_.tolerance.needsFlip());
  args_.reference = reference_.reference(args_.b);
  return runCompare(args_);
}

namespace {

// compare --out's figures, with the verdict (the same JSON as --json).
constexpr const char* kComparisonJson = "comparison.json";

// Refuses the outputs that cannot be written, before anything is read; the --out set.
std::optional<core::OutputDirectory> prepareOutputs(const CompareArgs& args) {
  if (!args.heatmap.empty()) checkOutputFile(args.heatmap, {".png"});
  if (!args.json.empty()) checkOutputFile(args.json, {".json"});
  if (!args.flip.map.empty()) checkOutputFile(args.flip.map, {".png"});
  if (!args.flip.values.empty()) checkOutputFile(args.flip.values, {".exr"});
  const std::string sceneFile = args.reference ? args.reference->scene : "";
  for (const std::string& out : {args.heatmap, args.json, args.flip.map, args.flip.values})
    if (!out.empty()) checkNotAnInput(out, {args.a, args.b, sceneFile, args.mask});
  if (args.outDir.empty()) return std::nullopt;
  // The set replaces the directory: it must not take an input with it.
  std::vector<std::string> names = compare::comparisonPictureNames();
  names.insert(names.end(), {kComparisonJson, report::kReportName});
  checkNoneIsAnInput(args.outDir, names, {args.a, args.b, sceneFile});
  return std::optional<core::OutputDirectory>(std::in_place, args.outDir, names);
}

struct ImagePair {
  compare::ComparisonInputs in;  // A and B, as bytes too when both are 8-bit PNGs
  std::string bName;             // B's file, or what rendered it
  // With --scene: what rendered B (its description, and GL's platform and device).
  std::string bDescription;
  report::ProvenanceKeys bProvenance;
};

// Two files are read at the same time, as bytes when they are 8-bit PNGs and nothing below
// needs their floats. A reference is rendered after A, at A's size.
ImagePair readPair(const CompareArgs& args, bool floats) {
  ImagePair p;
  if (args.reference) {
    p.in.a = compare::readImage(args.a);
    ReferenceImage b = renderReference(*args.reference, p.in.a.width, p.in.a.height, args.a);
    p.in.b = std::move(b.image);
    p.bDescription = std::move(b.description);
    p.bProvenance = std::move(b.provenance);
  } else {
    p.in = compare::readComparisonInputs(args.a, args.b, floats);
  }
  p.bName = args.reference ? referenceName(*args.reference) : args.b;
  return p;
}

// ꟻLIP of the pair when asked for: A is its reference; each file's encoding from its bytes,
// a rendered B linear.
std::optional<compare::FlipRequest> flipRequest(const CompareArgs& args, const ImagePair& p) {
  if (!args.flip.options) return std::nullopt;
  const core::Image& a = p.in.a;
  core::MemoryBudget::require(
      compare::imageNeed(a.width, a.height) * 2 + compare::comparisonNeed(a.width, a.height) +
          compare::flipNeed(a.width, a.height, args.flip.options->ppd),
      "comparing two " + core::sizeText(a.width, a.height) + " images with ꟻLIP");
  return compare::FlipRequest{
      *args.flip.options,
      compare::FlipReference::A,
      compare::pixelEncodingOf(args.a),
      args.reference ? compare::PixelEncoding::Linear : compare::pixelEncodingOf(args.b),
      args.a,
      p.bName};
}

compare::Comparison comparePair(const CompareArgs& args, ImagePair& p, bool pictures) {
  const core::Image& a = p.in.a;
  core::MemoryBudget::require(compare::imageNeed(a.width, a.height) +
                                  compare::imageNeed(p.in.b.width, p.in.b.height) +
                                  compare::comparisonNeed(a.width, a.height),
                              "comparing two " + core::sizeText(a.width, a.height) + " images");
  // A crop outside the image is refused before any output is written.
  if (pictures) (void)compare::heatmapLayout(a.width, a.height, args.pictures);
  std::optional<core::Image> mask;
  if (!args.mask.empty()) mask = compare::readImage(args.mask);
  compare::Comparison c = p.in.compareWith({.edgeTolerancePx = args.tolerance.edgeTolerancePx,
                                            .overThreshold = args.overThreshold,
                                            .mask = mask ? &*mask : nullptr,
                                            .ignoreAa = args.ignoreAa,
                                            .flip = flipRequest(args, p)});
  p.in.bytesA.reset();
  p.in.bytesB.reset();
  return c;
}

void printComparison(const CompareArgs& args, const ImagePair& p, const compare::Comparison& c) {
  const core::Image& a = p.in.a;
  std::printf("phongdiff compare: %s vs %s (%dx%d)\n", args.a.c_str(), p.bName.c_str(), a.width,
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
}

nlohmann::json compareJson(const CompareArgs& args, const ImagePair& p,
                           const compare::Comparison& c, const report::Verdict& v) {
  nlohmann::json j = report::comparisonJson(c, args.tolerance, v);
  if (args.reference) {  // what B is: compare rendered it
    j["reference"] = {{"scene", sceneWord(*args.reference)},
                      {"renderer", scene::rendererKindName(args.reference->renderer)},
                      {"shading", scene::shadingName(args.reference->options.shading)},
                      {"description", p.bDescription}};
    report::addProvenance(j["reference"], p.bProvenance);
  }
  return j;
}

// Captions of A and B: their file names, or the paths as given when the names agree.
std::array<std::string, 2> pictureLabels(const std::string& a, const std::string& b) {
  const std::string na = std::filesystem::path(a).filename().string();
  const std::string nb = std::filesystem::path(b).filename().string();
  if (na == nb || na.empty() || nb.empty()) return {a, b};
  return {na, nb};
}

void writeOutDir(core::OutputDirectory& out, const CompareArgs& args, const ImagePair& p,
                 const compare::Comparison& c, const report::Verdict& v, const nlohmann::json& j) {
  const auto labels = pictureLabels(args.a, p.bName);
  compare::writeComparisonPictures(out, p.in.a, p.in.b, c, {args.pictures, labels});
  out.write(kComparisonJson,
            [&j](const std::string& path) { core::writeTextFileAtomic(path, j.dump(2) + "\n"); });
  std::vector<std::string> madeBy;
  if (args.reference)
    madeBy.push_back(labels[1] + ": " + report::madeByText(p.bDescription, p.bProvenance));
  report::writeCompareReport(out, "compare: " + args.a + " vs " + p.bName,
                             labels[0] + " vs " + labels[1], c, v, args.tolerance, labels[0],
                             labels[1], madeBy);
  out.commit();
}

}  // namespace

int runCompare(const CompareArgs& args) {
  std::optional<core::OutputDirectory> outDir = prepareOutputs(args);
  ImagePair p = readPair(args, outDir || report::judgeReadsPixels(args.tolerance));
  const compare::Comparison c = comparePair(args, p, !args.heatmap.empty() || outDir);
  printComparison(args, p, c);
  const report::Verdict v = report::judge(c, p.in.a, p.in.b, args.tolerance);
  const int code = printVerdict(v);
  const nlohmann::json j = compareJson(args, p, c, v);
  if (!args.json.empty()) core::writeTextFileAtomic(args.json, j.dump(2) + "\n");
  // Without --out the images are done with: the heatmap's picture takes their memory, which
  // costs less than fresh memory (docs/compare-speed.md).
  if (!outDir) p.in.a = p.in.b = core::Image{};
  if (!args.heatmap.empty()) compare::writeHeatmap(args.heatmap, c.errors, args.pictures);
  if (!args.flip.map.empty())
    compare::writeFlipMap(args.flip.map, *c.flip, *c.metrics.flip, args.pictures);
  if (!args.flip.values.empty()) compare::writeFlipValues(args.flip.values, *c.flip);
  if (outDir) writeOutDir(*outDir, args, p, c, v, j);
  return code;
}

}  // namespace phongdiff::app
