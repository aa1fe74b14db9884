#pragma once
// `phongdiff diagnose SCENE IMAGE`: which common mistake explains a user's render
// (docs/diagnose.md).
#include <string>

#include "Command.hpp"
#include "MemoryOption.hpp"
#include "RenderArgs.hpp"
#include "RenderOptionGroup.hpp"

namespace phongdiff::app {

struct DiagnoseArgs {
  RenderArgs render;   // scene ("" the default scene), options and --size set `correct`
  std::string image;   // the user's render (.png or .exr)
  std::string json;    // --json
  std::string outDir;  // --out: pictures of the residual and diagnosis.json
};

class DiagnoseCommand final : public Command {
 public:
  CLI::App& addTo(CLI::App& cli) override;
  int run() override;

 private:
  DiagnoseArgs args_;
  std::string scene_;  // as given: 'default' names the built-in scene
  RenderOptionGroup render_;
  MemoryOption memory_;
};

// Exit 0 when the image is the scene as it should be, 1 when a mistake explains it or
// none does.
int runDiagnose(const DiagnoseArgs& args);

}  // namespace phongdiff::app
