#pragma once
// The command line that explains one pixel, which check and compare --scene print beside
// their worst shading pixel (docs/cli.md "explain").
#include <string>

#include "RenderArgs.hpp"

namespace phongdiff::app {

// "phongdiff explain SCENE --pixel X,Y [the options of `render` that differ from the
// defaults] [--image IMAGE]": the scene "" is the default scene; words are quoted for a
// POSIX shell where needed.
std::string explainCommand(const RenderArgs& render, int x, int y, const std::string& image = "");

}  // namespace phongdiff::app
