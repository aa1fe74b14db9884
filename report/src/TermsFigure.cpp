#include "phongdiff/report/TermsFigure.hpp"

#include <nlohmann/json.hpp>

#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/TriptychGrid.hpp"
#include "phongdiff/core/AtomicFile.hpp"
#include "phongdiff/core/TextFormat.hpp"
#include "phongdiff/scene/RenderOptionWords.hpp"

namespace phongdiff::report {

namespace {

struct TermsRow {
  const char* name;
  scene::Terms terms;
};

constexpr TermsRow kTermsRows[] = {{"ambient", {true, false, false}},
                                   {"diffuse", {false, true, false}},
                                   {"specular", {false, false, true}},
                                   {"all", {true, true, true}}};

// The third panel's caption, short enough for a 200-pixel panel: what the cell is about.
std::string psnrCaption(const std::optional<double>& db) {
  if (!db) return "identical";
  return core::formatText("PSNR %.1f dB", *db);
}

}  // namespace

void writeTermsFigure(const scene::Scene& scene, const scene::RenderOptions& options,
                      const std::string& backend, const RendererMaker& makeRenderer,
                      const compare::HeatmapOptions& pictures, const core::OutputDirectory& out) {
  const auto render = [&](scene::RendererKind kind, const scene::RenderOptions& o) {
    const auto renderer = makeRenderer(kind, backend);
    renderer->prepare(scene, o);
    return renderer->render();
  };
  compare::TriptychGrid grid(8, {0, 0, 0});
  nlohmann::json cells = nlohmann::json::array();
  for (std::size_t r = 0; r < std::size(kTermsRows); ++r) {
    const TermsRow& row = kTermsRows[r];
    for (const scene::Shading shading : {scene::Shading::Gouraud, scene::Shading::Phong}) {
      scene::RenderOptions o = options;
      o.terms = row.terms;
      o.shading = shading;
      const core::Image sw = render(scene::RendererKind::Software, o);
      const core::Image gl = render(scene::RendererKind::Gl, o);
      const compare::Comparison c = compare::compare(sw, gl);
      const std::string what = std::string(scene::shadingName(shading)) + " " + row.name;
      grid.add(r, sw, gl, c.errors,
               {what + ": software", what + ": GL", psnrCaption(c.metrics.all.psnrDb)}, pictures);
      const compare::Metrics& m = c.metrics;
      cells.push_back(
          {{"terms", row.name},
           {"shading", scene::shadingName(shading)},
           {"psnr_db", m.all.psnrDb ? nlohmann::json(*m.all.psnrDb) : nlohmann::json(nullptr)},
           {"max_abs_error", m.all.maxAbsError},
           {"coverage_mismatch", m.all.coverageMismatch},
           {"visibility_mismatch", m.classes.visibility.pixels}});
    }
  }
  out.write("terms.png", [&](const std::string& path) { grid.writePng(path); });
  const nlohmann::json doc = {{"scene", scene.name},
                              {"width", scene.image.width},
                              {"height", scene.image.height},
                              {"rows", {"ambient", "diffuse", "specular", "all"}},
                              {"columns", {"gouraud", "phong"}},
                              {"cells", cells}};
  out.write("terms.json",
            [&](const std::string& path) { core::writeTextFileAtomic(path, doc.dump(2) + "\n"); });
}

}  // namespace phongdiff::report
