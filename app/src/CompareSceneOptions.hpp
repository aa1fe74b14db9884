#pragma once
// compare's second image: a file B, or with --scene a render (docs/cli.md). The render
// options only mean something with --scene, so without it they are refused, not ignored.
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "RenderArgs.hpp"
#include "RenderOptionGroup.hpp"

namespace phongdiff::app {

class CompareSceneOptions {
 public:
  // --scene, --renderer (default gl) and the render options.
  void addTo(CLI::App& cmd);
  // After the parse, with compare's positional B (`b`, "" when not given): the render
  // that is B, or nullopt for the file B. Throws core::InputError for neither or both,
  // an empty --scene, or a render option without --scene.
  std::optional<RenderArgs> reference(const std::string& b);

 private:
  std::string scene_;
  CLI::Option* sceneOption_ = nullptr;
  RenderArgs render_;
  RenderOptionGroup group_;
  std::vector<const CLI::Option*> renderOptions_;  // --renderer and the group's
};

}  // namespace phongdiff::app
