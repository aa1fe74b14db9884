#pragma once
// `phongdiff explain SCENE --pixel X,Y`: what software, GL and the oracle made of one
// pixel (docs/explain.md).
#include <string>

#include "Command.hpp"
#include "MemoryOption.hpp"
#include "RenderArgs.hpp"
#include "RenderOptionGroup.hpp"

namespace phongdiff::app {

struct ExplainArgs {
  RenderArgs render;  // scene, options, size, backend; renderer and output unused
  std::string pixel;  // "X,Y", row 0 at the top
  std::string image;  // --image: the user's render of the same scene
  std::string json;   // --json: also write the explanation as JSON
};

class ExplainCommand final : public Command {
 public:
  CLI::App& addTo(CLI::App& cli) override;
  int run() override;

 private:
  ExplainArgs args_;
  RenderOptionGroup render_;
  MemoryOption memory_;
};

int runExplain(const ExplainArgs& args);

}  // namespace phongdiff::app
