#include "RenderArgs.hpp"

#include "phongdiff/scene/ImageSize.hpp"
#include "phongdiff/scene/SceneLoader.hpp"

namespace phongdiff::app {

scene::Scene loadFor(const RenderArgs& args) {
  scene::Scene s = args.scene.empty() ? scene::defaultScene() : scene::loadScene(args.scene);
  if (args.size) scene::setImageSize(s, args.size->first, args.size->second);
  return s;
}

std::string sceneWord(const RenderArgs& args) {
  return args.scene.empty() ? "default" : args.scene;
}

}  // namespace phongdiff::app
