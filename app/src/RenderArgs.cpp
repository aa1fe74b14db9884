#include "RenderArgs.hpp"

#include "OptionParsing.hpp"
#include "OutputChecks.hpp"
#include "phongdiff/core/AtomicFile.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/scene/ImageSize.hpp"
#include "phongdiff/scene/MeshImport.hpp"
#include "phongdiff/scene/ModelSceneFile.hpp"
#include "phongdiff/scene/SceneLoader.hpp"

namespace phongdiff::app {

namespace {

scene::Scene loadScene(const RenderArgs& args, std::optional<std::pair<int, int>> frameSize) {
  if (!args.sceneOut.empty() && !scene::isMeshFile(args.scene))
    throw core::InputError(
        "--scene-out: expected a model file as the scene (.obj, .off, .ply, "
        ".stl, .gltf or .glb), got " +
        (args.scene.empty() ? std::string("the built-in default scene")
                            : "'" + shortText(args.scene) + "'"));
  if (args.scene.empty()) return scene::defaultScene();
  if (!args.sceneOut.empty()) checkOutputFile(args.sceneOut, {".json"});
  scene::SceneDefaults defaults;
  defaults.view = args.view;
  defaults.size = frameSize ? frameSize : args.size;
  scene::Scene s = scene::loadScene(args.scene, defaults);
  if (!args.sceneOut.empty())
    core::writeTextFileAtomic(args.sceneOut, scene::modelSceneFileText(s, args.sceneOut));
  return s;
}

}  // namespace

scene::Scene loadFor(const RenderArgs& args, std::optional<std::pair<int, int>> frameSize) {
  scene::Scene s = loadScene(args, frameSize);
  if (args.size) scene::setImageSize(s, args.size->first, args.size->second);
  return s;
}

std::string sceneWord(const RenderArgs& args) {
  return args.scene.empty() ? "default" : args.scene;
}

}  // namespace phongdiff::app
