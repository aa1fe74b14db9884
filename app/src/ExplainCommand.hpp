#pragma once
// `phongdiff explain SCENE --pixel X,Y`: what software, GL and the oracle made of one
// pixel (docs/explain.md); and the command line that explains a pixel, for summaries.
#include <optional>
#include <string>

#include "Commands.hpp"

namespace phongdiff::app {

struct ExplainArgs {
  RenderArgs render;  // scene, options, size, backend; renderer and output unused
  std::string pixel;  // "X,Y", row 0 at the top
  std::string image;  // --image: the user's render of the same scene
  std::string json;   // --json: also write the explanation as JSON
};

int runExplain(const ExplainArgs& args);

// "phongdiff explain SCENE --pixel X,Y [the options of `render` that differ from the
// defaults] [--image IMAGE]": the scene "" is the default scene; words are quoted for a
// POSIX shell where needed.
std::string explainCommand(const RenderArgs& render, int x, int y, const std::string& image = "");

}  // namespace phongdiff::app
