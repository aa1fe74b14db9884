#include "ReferenceRender.hpp"

#include "RenderArgs.hpp"
#include "TimedRender.hpp"
#include "phongdiff/compare/ComparisonMemory.hpp"
#include "phongdiff/compare/NonFinite.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/core/TextFormat.hpp"
#include "phongdiff/renderers/RendererFactory.hpp"
#include "phongdiff/scene/ImageSize.hpp"
#include "phongdiff/scene/SceneLoader.hpp"

namespace phongdiff::app {

ReferenceImage renderReference(const RenderArgs& args, int width, int height,
                               const std::string& imagePath) {
  // Before the scene is loaded: a wrong --size is the user's to fix whatever the scene.
  if (args.size && (args.size->first != width || args.size->second != height))
    throw core::InputError("--size " + core::sizeText(args.size->first, args.size->second) +
                           ": differs from the size of " + imagePath + ", " +
                           core::sizeText(width, height) +
                           "; expected the reference at the size of the image it is compared "
                           "with");
  scene::Scene s = loadFor(args, std::pair{width, height});
  scene::setImageSize(s, width, height);
  auto renderer = renderers::makeRenderer(args.renderer, args.backend, args.gl);
  core::MemoryBudget::require(
      renderers::rendererMemoryNeed(args.renderer, s) + 2 * compare::imageNeed(width, height),
      "a " + core::sizeText(width, height) + " reference render of " +
          std::to_string(s.triangleCount()) + " triangles (" +
          scene::rendererKindName(args.renderer) + ") beside the image it is compared with");
  renderer->prepare(s, args.options);
  ReferenceImage out{renderer->render(), renderer->description(), renderer->provenance()};
  // As for render: a reference that carries a non-finite pixel would pass our bug off as
  // the user's error.
  compare::refuseNonFinite(out.image, out.description);
  return out;
}

std::string referenceName(const RenderArgs& args) {
  return scene::rendererKindName(args.renderer) + " render of " + sceneWord(args);
}

}  // namespace phongdiff::app
