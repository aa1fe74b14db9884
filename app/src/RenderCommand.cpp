#include "RenderCommand.hpp"

#include <cstdio>

#include "OutputChecks.hpp"
#include "TimedRender.hpp"
#include "phongdiff/compare/ComparisonMemory.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/compare/NonFinite.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/core/TextFormat.hpp"
#include "phongdiff/renderers/RendererFactory.hpp"
#include "phongdiff/scene/ImageSize.hpp"

namespace phongdiff::app {

CLI::App& RenderCommand::addTo(CLI::App& cli) {
  CLI::App& cmd = *cli.add_subcommand("render", "render a scene to a PNG or EXR image");
  cmd.add_option("scene", args_.scene, "scene file (default: the built-in default scene)");
  addRendererOption(cmd, args_.renderer, "software | gl | oracle");
  render_.addTo(cmd, args_);
  cmd.add_option("--repeat", args_.repeat, "time N frames after a warm-up")
      ->check(CLI::Range(0, 100000));
  cmd.add_option("-o,--output", args_.output, "output image (.png or .exr)")->required();
  memory_.addTo(cmd);
  return cmd;
}

int RenderCommand::run() {
  memory_.apply();
  render_.apply(args_);
  return runRender(args_);
}

int runRender(const RenderArgs& args) {
  checkImageOutputPath(args.output);
  const scene::Scene s = loadFor(args);
  for (const std::string& line : s.imported.describe())
    std::fprintf(stderr, "%s: %s\n", s.sourcePath.c_str(), line.c_str());
  auto renderer = renderers::makeRenderer(args.renderer, args.backend, args.gl);
  const std::string& name = scene::rendererKindName(args.renderer);
  core::MemoryBudget::require(renderers::rendererMemoryNeed(args.renderer, s) +
                                  compare::imageWriteNeed(s.image.width, s.image.height),
                              "a " + core::sizeText(s.image.width, s.image.height) + " render of " +
                                  std::to_string(s.triangleCount()) + " triangles (" + name + ")");
  const TimedRender r = renderTimed(*renderer, s, args);
  compare::refuseNonFinite(r.image, r.description);
  if (args.repeat > 0) std::fprintf(stderr, "%s\n", r.times.summary().c_str());
  compare::writeImage(args.output, r.image);
  return 0;
}

}  // namespace phongdiff::app
