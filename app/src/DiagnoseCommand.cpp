#include "DiagnoseCommand.hpp"

#include <chrono>
#include <cstdio>
#include <optional>

#include <nlohmann/json.hpp>

#include "ExitCode.hpp"
#include "OutputChecks.hpp"
#include "RenderArgs.hpp"
#include "phongdiff/compare/Heatmap.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/compare/Triptych.hpp"
#include "phongdiff/core/AtomicFile.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/OutputDirectory.hpp"
#include "phongdiff/core/TextFormat.hpp"
#include "phongdiff/diagnose/Diagnosis.hpp"
#include "phongdiff/scene/ImageSize.hpp"
#include "phongdiff/scene/RenderOptionWords.hpp"
#include "phongdiff/scene/SceneLoader.hpp"

namespace phongdiff::app {

CLI::App& DiagnoseCommand::addTo(CLI::App& cli) {
  CLI::App& cmd = *cli.add_subcommand(
      "diagnose", "which common implementation mistake explains your render of a scene");
  cmd.add_option("scene", scene_, "scene file ('default': the built-in default scene)")->required();
  cmd.add_option("image", args_.image, "your render (.png or .exr)")->required();
  render_.addTo(cmd, args_.render);
  cmd.add_option("--json", args_.json, "write the ranking as JSON");
  cmd.add_option("--out", args_.outDir,
                 "write the residual's pictures and diagnosis.json into DIR (replaced as a "
                 "whole)");
  memory_.addTo(cmd);
  return cmd;
}

int DiagnoseCommand::run() {
  memory_.apply();
  render_.apply(args_.render);
  args_.render.scene = scene_ == "default" ? "" : scene_;
  return runDiagnose(args_);
}

namespace {

const std::vector<std::string> kDiagnoseOutputs = {
    "user.png",    "best.png",      "correct.png", "residual.png", "correct_heatmap.png",
    "summary.png", "diagnosis.json"};

constexpr std::size_t kRowsShown = 12;

void printRow(std::size_t rank, const diagnose::VariantResult& r) {
  const compare::DifferenceClasses& c = r.metrics.classes;
  std::printf("  %4zu  %-30s %10s %8.1f%% %9ld %9ld %9ld\n", rank, r.variant.name().c_str(),
              diagnose::psnrText(r.metrics).c_str(), 100.0 * r.score.matchedShare,
              c.coverage.overThresholdPixels, c.shading.overThresholdPixels,
              c.background.overThresholdPixels);
}

void printRanking(const diagnose::Diagnosis& d) {
  // Matched: within 1/255; the unmatched pixels by difference class (docs/metrics.md).
  std::printf("  %4s  %-30s %10s %9s   unmatched: coverage, shading, background\n", "rank",
              "variant", "PSNR", "matched");
  bool correctShown = false;
  for (std::size_t i = 0; i < d.ranking.size() && i < kRowsShown; ++i) {
    printRow(i + 1, d.ranking[i]);
    correctShown = correctShown || d.ranking[i].variant.isCorrect();
  }
  if (d.ranking.size() > kRowsShown)
    std::printf("  %4s  (%zu more in the JSON)\n", "...", d.ranking.size() - kRowsShown);
  if (!correctShown)
    for (std::size_t i = kRowsShown; i < d.ranking.size(); ++i)
      if (d.ranking[i].variant.isCorrect()) printRow(i + 1, d.ranking[i]);
}

// The tie rule, said: which variants explain the image as well as the best.
void printTies(const diagnose::Diagnosis& d) {
  const std::vector<std::string> tied = d.tiedWithBest();
  if (tied.empty()) return;
  std::string names;
  for (std::size_t i = 0; i < tied.size() && i < 4; ++i) {
    if (i > 0) names += ", ";
    names += tied[i];
  }
  if (tied.size() > 4) names += " and " + std::to_string(tied.size() - 4) + " more";
  std::printf("ties: %s match%s as well (within %.2g dB); the simpler explanation, %s, is named\n",
              names.c_str(), tied.size() == 1 ? "es" : "", d.rule.tieDb,
              d.best().variant.name().c_str());
}

void printResidual(const diagnose::Diagnosis& d, const std::string& outDir) {
  const compare::Figures& f = d.residual.metrics.all;
  const long differing = f.overThresholdPixels;  // the residual's threshold is 1/255
  const double share = f.pixels > 0 ? 100.0 * double(differing) / double(f.pixels) : 0.0;
  std::printf("residual after %s: %ld pixel%s (%.2f%%) differ%s by more than 1/255",
              d.best().variant.name().c_str(), differing, differing == 1 ? "" : "s", share,
              differing == 1 ? "s" : "");
  if (f.maxAbsErrorChannel >= 0)
    std::printf(", max %.3g at (%d, %d)", f.maxAbsError, f.maxAbsErrorX, f.maxAbsErrorY);
  if (!outDir.empty()) std::printf("; heatmap %s/residual.png", outDir.c_str());
  std::printf("\n");
}

// Refuses the outputs that cannot be written, before anything is read; the --out set.
std::optional<core::OutputDirectory> prepareOutputs(const DiagnoseArgs& args) {
  if (!args.json.empty()) {
    checkOutputFile(args.json, {".json"});
    checkNotAnInput(args.json, {args.image, args.render.scene});
  }
  if (args.outDir.empty()) return std::nullopt;
  checkNoneIsAnInput(args.outDir, kDiagnoseOutputs, {args.image, args.render.scene});
  return std::optional<core::OutputDirectory>(std::in_place, args.outDir, kDiagnoseOutputs);
}

// The scene at the size of the user's image (--size, when given, must be that size), and
// the memory of the diagnosis checked against --max-memory.
scene::Scene sceneFor(const DiagnoseArgs& args, const core::Image& user) {
  if (args.render.size &&
      (args.render.size->first != user.width || args.render.size->second != user.height))
    throw core::InputError("--size " +
                           core::sizeText(args.render.size->first, args.render.size->second) +
                           ": differs from the size of " + args.image + ", " +
                           core::sizeText(user.width, user.height) +
                           "; expected the scene rendered at the size of the image");
  scene::Scene s = loadFor(args.render, std::pair{user.width, user.height});
  scene::setImageSize(s, user.width, user.height);
  diagnose::requireDiagnosisMemory(user.width, user.height);
  return s;
}

void printDiagnosis(const DiagnoseArgs& args, const diagnose::Diagnosis& d, double seconds) {
  std::printf(
      "phongdiff diagnose: %s against %s (%s shading, %dx%d): %zu variants, %d renders, "
      "%.2f s\n",
      args.image.c_str(), sceneWord(args.render).c_str(),
      scene::shadingName(args.render.options.shading), d.user.width, d.user.height,
      d.ranking.size(), d.renders, seconds);
  printRanking(d);
  std::printf("best: %s\n", d.headline().c_str());
  printTies(d);
  printResidual(d, args.outDir);
}

void writeOutDir(core::OutputDirectory& out, const diagnose::Diagnosis& d,
                 const nlohmann::json& j) {
  const auto image = [&out](const char* name, const core::Image& im) {
    out.write(name, [&im](const std::string& path) { compare::writeImage(path, im); });
  };
  image("user.png", d.user);
  image("best.png", d.bestImage);
  image("correct.png", d.correctImage);
  out.write("residual.png",
            [&d](const std::string& path) { compare::writeHeatmap(path, d.residual.errors); });
  out.write("correct_heatmap.png", [&](const std::string& path) {
    compare::writeHeatmap(path, compare::compare(d.user, d.correctImage, {.ssim = false}).errors);
  });
  out.write("summary.png", [&d](const std::string& path) {
    compare::writeTriptych(path, d.user, d.bestImage, d.residual.errors,
                           {"your image", d.best().variant.name(), "residual"});
  });
  out.write("diagnosis.json",
            [&j](const std::string& path) { core::writeTextFileAtomic(path, j.dump(2) + "\n"); });
  out.commit();
}

}  // namespace

int runDiagnose(const DiagnoseArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  std::optional<core::OutputDirectory> out = prepareOutputs(args);
  const core::Image user = compare::readImage(args.image);
  const scene::Scene s = sceneFor(args, user);
  diagnose::DiagnoseOptions options;
  options.render = args.render.options;
  options.progress = [](const std::string& line) {
    std::fprintf(stderr, "diagnose: %s\n", line.c_str());
  };
  const diagnose::Diagnosis d = diagnose::diagnose(s, user, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  printDiagnosis(args, d, seconds);

  nlohmann::json j = d.toJson();
  j["image"] = args.image;
  j["scene"] = sceneWord(args.render);
  j["shading"] = scene::shadingName(args.render.options.shading);
  if (!args.json.empty()) core::writeTextFileAtomic(args.json, j.dump(2) + "\n");
  if (out) writeOutDir(*out, d, j);
  return d.finding == diagnose::Finding::Correct ? core::kExitOk : core::kExitOutsideThresholds;
}

}  // namespace phongdiff::app
