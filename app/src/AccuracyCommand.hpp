#pragma once
// `phongdiff accuracy SCENE...`: every scene rendered by software (float), the
// oracle (double) and GL; one table row per scene (docs/accuracy.md is made by it).
#include <string>
#include <vector>

#include "Command.hpp"
#include "MemoryOption.hpp"
#include "RenderArgs.hpp"
#include "RenderOptionGroup.hpp"

namespace phongdiff::app {

struct AccuracyArgs {
  std::vector<std::string> scenes;
  RenderArgs render;     // shading and other options; scene/renderer/output unused
  std::string markdown;  // write the table here (else only stdout)
  std::string json;      // all metrics per scene
  std::string bounds;    // JSON {scene name: {bound: value}}: checked, shown in the table
};

class AccuracyCommand final : public Command {
 public:
  CLI::App& addTo(CLI::App& cli) override;
  int run() override;

 private:
  AccuracyArgs args_;
  RenderOptionGroup render_;
  MemoryOption memory_;
};

// 0, or 1 when a scene misses its bounds or has a non-finite pixel.
int runAccuracy(const AccuracyArgs& args);

}  // namespace phongdiff::app
