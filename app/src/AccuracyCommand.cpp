#include "AccuracyCommand.hpp"

#include "RenderArgs.hpp"
#include "phongdiff/scene/MeshImport.hpp"

#include <cstdio>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "OutputChecks.hpp"
#include "RunMemory.hpp"
#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/Metrics.hpp"
#include "phongdiff/compare/NonFinite.hpp"
#include "phongdiff/core/AtomicFile.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/renderers/RendererFactory.hpp"
#include "phongdiff/report/AccuracyTable.hpp"
#include "phongdiff/report/Provenance.hpp"
#include "phongdiff/scene/ImageSize.hpp"
#include "phongdiff/scene/SceneLoader.hpp"

namespace phongdiff::app {

CLI::App& AccuracyCommand::addTo(CLI::App& cli) {
  CLI::App& cmd = *cli.add_subcommand(
      "accuracy", "render scenes with software, oracle and GL; one table row per scene");
  cmd.add_option("scenes", args_.scenes, "scene files")->required();
  render_.addTo(cmd, args_.render);
  cmd.add_option("--markdown", args_.markdown, "write the table (.md)");
  cmd.add_option("--json", args_.json, "write all metrics per scene (.json)");
  cmd.add_option("--bounds", args_.bounds, "JSON of per-scene bounds; exit 1 when one is not met");
  memory_.addTo(cmd);
  return cmd;
}

int AccuracyCommand::run() {
  memory_.apply();
  render_.apply(args_.render);
  return runAccuracy(args_);
}

namespace {

using nlohmann::json;
using scene::RendererKind;

json readJsonFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw core::InputError(path, "", "cannot read");
  try {
    return json::parse(in);
  } catch (const json::parse_error& e) {
    throw core::InputError(path, "", std::string("malformed JSON: ") + e.what());
  }
}

// The three renderers, kept for every scene of the run.
struct Renderers {
  std::unique_ptr<scene::Renderer> software, gl, oracle;
};

// One scene's row: its three renders and their comparisons, checked against its bound.
report::AccuracyRow measure(Renderers& r, const std::string& path, const json& bounds,
                            const AccuracyArgs& args) {
  RenderArgs one = args.render;
  one.scene = path;
  scene::Scene s = loadFor(one);
  requireThreeRendererRun(s, "accuracy run", true);
  report::AccuracyRow row;
  row.name = s.name;
  row.triangles = s.triangleCount();
  if (!scene::isMeshFile(path)) row.description = readJsonFile(path).value("description", "");
  const auto draw = [&](scene::Renderer& renderer) {
    renderer.prepare(s, args.render.options);
    return renderer.render();
  };
  const core::Image a = draw(*r.software), b = draw(*r.gl), o = draw(*r.oracle);
  row.nonFinite[0] = compare::countNonFinitePixels(a);
  row.nonFinite[1] = compare::countNonFinitePixels(b);
  row.nonFinite[2] = compare::countNonFinitePixels(o);
  row.swGl = compare::compare(a, b).metrics;
  row.swOracle = compare::compare(a, o).metrics;
  row.glOracle = compare::compare(b, o).metrics;
  row.bound = report::accuracyBoundFor(bounds, row.name);
  report::checkAccuracyBounds(row);
  return row;
}

json rowJson(const report::AccuracyRow& r) {
  return {{"software_vs_gl", r.swGl.toJson()},
          {"software_vs_oracle", r.swOracle.toJson()},
          {"gl_vs_oracle", r.glOracle.toJson()},
          {"non_finite",
           {{"software", r.nonFinite[0]}, {"gl", r.nonFinite[1]}, {"oracle", r.nonFinite[2]}}},
          {"bound", r.bound},
          {"pass", r.failures.empty()}};
}

}  // namespace

int runAccuracy(const AccuracyArgs& args) {
  if (!args.markdown.empty()) checkOutputFile(args.markdown, {".md"});
  if (!args.json.empty()) checkOutputFile(args.json, {".json"});
  std::vector<std::string> inputs = args.scenes;
  inputs.push_back(args.bounds);
  for (const std::string& out : {args.markdown, args.json})
    if (!out.empty()) checkNotAnInput(out, inputs);
  const json bounds = args.bounds.empty() ? json::object() : readJsonFile(args.bounds);
  report::validateAccuracyBounds(bounds, args.bounds);
  Renderers r;
  r.software = renderers::makeRenderer(RendererKind::Software, args.render.backend);
  r.oracle = renderers::makeRenderer(RendererKind::Oracle, args.render.backend);
  r.gl = renderers::makeRenderer(RendererKind::Gl, args.render.backend, args.render.gl);

  std::vector<report::AccuracyRow> rows;
  json all = json::object();
  for (const std::string& path : args.scenes) {
    report::AccuracyRow row = measure(r, path, bounds, args);
    std::printf("%-20s %s\n", row.name.c_str(), row.failures.empty() ? "ok" : "FAILED");
    for (const auto& f : row.failures) std::printf("  FAIL: %s\n", f.c_str());
    all[row.name] = rowJson(row);
    report::addProvenance(all[row.name], r.gl->provenance());  // what made the GL image
    rows.push_back(std::move(row));
  }
  const std::string table = report::accuracyMarkdownTable(rows);
  std::printf("\n%s", table.c_str());
  if (!args.markdown.empty()) core::writeTextFileAtomic(args.markdown, table);
  if (!args.json.empty()) core::writeTextFileAtomic(args.json, all.dump(2) + "\n");
  for (const report::AccuracyRow& row : rows)
    if (!row.failures.empty()) return 1;
  return 0;
}

}  // namespace phongdiff::app
