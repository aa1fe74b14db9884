#include "CompareSceneOptions.hpp"

#include "OptionParsing.hpp"
#include "phongdiff/core/InputError.hpp"

namespace phongdiff::app {

void CompareSceneOptions::addTo(CLI::App& cmd) {
  render_.renderer = scene::RendererKind::Gl;
  sceneOption_ = cmd.add_option(
      "--scene", scene_,
      "render B from this scene file ('default': the built-in default scene) at A's size");
  renderOptions_.push_back(
      addRendererOption(cmd, render_.renderer, "with --scene: software | gl | oracle"));
  const auto group = group_.addTo(cmd, render_);
  renderOptions_.insert(renderOptions_.end(), group.begin(), group.end());
}

std::optional<RenderArgs> CompareSceneOptions::reference(const std::string& b) {
  if (sceneOption_->count() == 0) {
    for (const CLI::Option* option : renderOptions_)
      if (option->count() > 0)
        throw core::InputError(option->get_name() +
                               ": a render option of compare --scene; expected --scene SCENE "
                               "with it");
    if (b.empty()) throw core::InputError("compare: expected two images A B, or A --scene SCENE");
    return std::nullopt;
  }
  if (!b.empty())
    throw core::InputError("compare: expected a second image or --scene, not both (got '" +
                           shortText(b) + "' and --scene)");
  if (scene_.empty())
    throw core::InputError(
        "--scene: expected a scene file or 'default' (the built-in default scene), got ''");
  group_.apply(render_);
  render_.scene = scene_ == "default" ? "" : scene_;
  return render_;
}

}  // namespace phongdiff::app
