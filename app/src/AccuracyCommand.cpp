#include "AccuracyCommand.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "OptionParsing.hpp"
#include "RendererFactory.hpp"
#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/Metrics.hpp"
#include "phongdiff/compare/NonFinite.hpp"
#include "phongdiff/core/AtomicFile.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/report/AccuracyTable.hpp"
#include "phongdiff/scene/ImageSize.hpp"
#include "phongdiff/scene/SceneLoader.hpp"

namespace phongdiff::app {

namespace {

using nlohmann::json;

json readJsonFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw core::InputError(path, "", "cannot read");
  try {
    return json::parse(in);
  } catch (const json::parse_error& e) {
    throw core::InputError(path, "", std::string("malformed JSON: ") + e.what());
  }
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
  auto software = makeRenderer("software", args.render.backend);
  auto oracle = makeRenderer("oracle", args.render.backend);
  auto gl = makeRenderer("gl", args.render.backend);
  const auto draw = [&](scene::Renderer& r, const scene::Scene& s) {
    r.prepare(s, args.render.options);
    return r.render();
  };

  std::vector<report::AccuracyRow> rows;
  json all = json::object();
  for (const std::string& path : args.scenes) {
    scene::Scene s = scene::loadScene(path);
    if (args.render.size) scene::setImageSize(s, args.render.size->first, args.render.size->second);
    requireThreeRendererRun(s, "accuracy run", true);
    report::AccuracyRow r;
    r.name = s.name;
    r.triangles = s.triangleCount();
    const json doc = readJsonFile(path);
    r.description = doc.value("description", "");
    const core::Image a = draw(*software, s), b = draw(*gl, s), o = draw(*oracle, s);
    r.nonFinite[0] = compare::countNonFinitePixels(a);
    r.nonFinite[1] = compare::countNonFinitePixels(b);
    r.nonFinite[2] = compare::countNonFinitePixels(o);
    r.swGl = compare::compare(a, b).metrics;
    r.swOracle = compare::compare(a, o).metrics;
    r.glOracle = compare::compare(b, o).metrics;
    r.bound = report::accuracyBoundFor(bounds, r.name);
    report::checkAccuracyBounds(r);
    std::printf("%-20s %s\n", r.name.c_str(), r.failures.empty() ? "ok" : "FAILED");
    for (const auto& f : r.failures) std::printf("  FAIL: %s\n", f.c_str());
    all[r.name] = {
        {"software_vs_gl", r.swGl.toJson()},
        {"software_vs_oracle", r.swOracle.toJson()},
        {"gl_vs_oracle", r.glOracle.toJson()},
        {"non_finite",
         {{"software", r.nonFinite[0]}, {"gl", r.nonFinite[1]}, {"oracle", r.nonFinite[2]}}},
        {"bound", r.bound},
        {"pass", r.failures.empty()}};
    rows.push_back(std::move(r));
  }
  const std::string table = report::accuracyMarkdownTable(rows);
  std::printf("\n%s", table.c_str());
  if (!args.markdown.empty()) core::writeTextFileAtomic(args.markdown, table);
  if (!args.json.empty()) core::writeTextFileAtomic(args.json, all.dump(2) + "\n");
  for (const report::AccuracyRow& r : rows)
    if (!r.failures.empty()) return 1;
  return 0;
}

}  // namespace phongdiff::app
