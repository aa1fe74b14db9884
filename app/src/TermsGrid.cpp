#include "TermsGrid.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/ImageGrid.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/compare/Triptych.hpp"
#include "phongdiff/core/AtomicFile.hpp"
#include "phongdiff/core/TextFormat.hpp"
#include "phongdiff/renderers/RendererFactory.hpp"
#include "phongdiff/scene/RenderOptionWords.hpp"

namespace phongdiff::app {

namespace {

struct Row {
  const char* name;
  scene::Terms terms;
};

constexpr Row kRows[] = {{"ambient", {true, false, false}},
                         {"diffuse", {false, true, false}},
                         {"specular", {false, false, true}},
                         {"all", {true, true, true}}};

std::string psnrText(const std::optional<double>& db) {
  if (!db) return "equal";
  return core::formatText("%.1f dB", *db);
}

core::Image renderOne(scene::RendererKind kind, const scene::Scene& s, const CheckArgs& args,
                      const scene::RenderOptions& options) {
  auto renderer = renderers::makeRenderer(kind, args.render.backend, args.render.gl);
  renderer->prepare(s, options);
  return renderer->render();
}

}  // namespace

void writeTermsGrid(const CheckArgs& args, const scene::Scene& s,
                    const core::OutputDirectory& out) {
  std::vector<std::vector<core::Image>> rows;
  nlohmann::json figures = nlohmann::json::array();
  for (const Row& row : kRows) {
    std::vector<core::Image> cells;
    for (const scene::Shading shading : {scene::Shading::Gouraud, scene::Shading::Phong}) {
      scene::RenderOptions options = args.render.options;
      options.terms = row.terms;
      options.shading = shading;
      const core::Image sw = renderOne(scene::RendererKind::Software, s, args, options);
      const core::Image gl = renderOne(scene::RendererKind::Gl, s, args, options);
      const compare::Comparison c = compare::compare(sw, gl);
      const std::string what = std::string(scene::shadingName(shading)) + " " + row.name;
      cells.push_back(compare::renderTriptych(
          sw, gl, c.errors,
          {what + ": software", what + ": GL", "|difference| " + psnrText(c.metrics.all.psnrDb)},
          args.pictures));
      figures.push_back({{"terms", row.name},
                         {"shading", scene::shadingName(shading)},
                         {"psnr_db", c.metrics.all.psnrDb ? nlohmann::json(*c.metrics.all.psnrDb)
                                                          : nlohmann::json(nullptr)},
                         {"max_abs_error", c.metrics.all.maxAbsError},
                         {"coverage_mismatch", c.metrics.all.coverageMismatch},
                         {"visibility_mismatch", c.metrics.classes.visibility.pixels}});
    }
    rows.push_back(std::move(cells));
  }
  const float fill[3] = {0.0f, 0.0f, 0.0f};
  const core::Image grid = compare::gridOf(rows, 8, fill);
  out.write("terms.png", [&](const std::string& path) { compare::writeImage(path, grid); });
  const nlohmann::json doc = {{"scene", s.name},
                              {"width", s.image.width},
                              {"height", s.image.height},
                              {"rows", {"ambient", "diffuse", "specular", "all"}},
                              {"columns", {"gouraud", "phong"}},
                              {"cells", figures}};
  out.write("terms.json",
            [&](const std::string& path) { core::writeTextFileAtomic(path, doc.dump(2) + "\n"); });
}

}  // namespace phongdiff::app
