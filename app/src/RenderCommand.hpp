#pragma once
// `phongdiff render [SCENE] -o OUT`: one image of a scene by one renderer (docs/cli.md).
#include "Command.hpp"
#include "MemoryOption.hpp"
#include "RenderArgs.hpp"
#include "RenderOptionGroup.hpp"

namespace phongdiff::app {

class RenderCommand final : public Command {
 public:
  CLI::App& addTo(CLI::App& cli) override;
  int run() override;

 private:
  RenderArgs args_;
  RenderOptionGroup render_;
  MemoryOption memory_;
};

// Renders args.scene with args.renderer into args.output (.png or .exr); 0.
int runRender(const RenderArgs& args);

}  // namespace phongdiff::app
