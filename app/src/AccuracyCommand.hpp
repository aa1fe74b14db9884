#pragma once
// `phongdiff accuracy SCENE...`: every scene rendered by software (float), the
// oracle (double) and GL; one table row per scene (docs/accuracy.md is made by it).
#include <string>
#include <vector>

#include "Commands.hpp"

namespace phongdiff::app {

struct AccuracyArgs {
  std::vector<std::string> scenes;
  RenderArgs render;     // shading and other options; scene/renderer/output unused
  std::string markdown;  // write the table here (else only stdout)
  std::string json;      // all metrics per scene
  std::string bounds;    // JSON {scene name: {bound: value}}: checked, shown in the table
};

int runAccuracy(const AccuracyArgs& args);

}  // namespace phongdiff::app
