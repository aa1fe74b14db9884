#pragma once
// `phongdiff diagnose SCENE IMAGE`: which common mistake explains a user's render
// (docs/diagnose.md). Parses nothing itself: main.cpp fills DiagnoseArgs.
#include <string>

#include "Commands.hpp"

namespace phongdiff::app {

struct DiagnoseArgs {
  RenderArgs render;   // scene ("" the default scene), options and --size set `correct`
  std::string image;   // the user's render (.png or .exr)
  std::string json;    // --json
  std::string outDir;  // --out: pictures of the residual and diagnosis.json
};

// Exit 0 when the image is the scene as it should be, 1 when a mistake explains it or
// none does.
int runDiagnose(const DiagnoseArgs& args);

}  // namespace phongdiff::app
