#pragma once
// One case of a regression suite (docs/regress.md): what to render (or which outside
// command to run), the golden it is compared with, and the tolerance it must meet.
#include <optional>
#include <string>
#include <utility>

#include "phongdiff/report/Tolerance.hpp"
#include "phongdiff/scene/RenderOptions.hpp"
#include "phongdiff/scene/RendererKind.hpp"

namespace phongdiff::report {

struct SuiteCase {
  std::string name;   // [A-Za-z0-9._-]+: it names the golden and the output files
  std::string where;  // its JSON pointer in the suite file, e.g. "/cases/2" (for messages)
  std::string scene;  // the scene file, absolute or relative to the working directory
  scene::RendererKind renderer = scene::RendererKind::Software;  // makes the tested image
  std::string backend = "llvmpipe";                              // GL driver: llvmpipe | softpipe
  scene::RenderOptions options;             // shader, terms, interp, visibility, planes, ...
  std::optional<std::pair<int, int>> size;  // overrides the scene's image size
  Tolerance tolerance;

  // An outside renderer: the shell command template ("" for none) and its time limit.
  // The tested image is then the command's {out}; the golden is made by goldenRenderer.
  std::string command;
  std::string outExtension = ".png";  // {out}'s extension: ".png" or ".exr"
  double timeoutSeconds = 60.0;
  scene::RendererKind goldenRenderer = scene::RendererKind::Gl;

  // The golden EXR file (its metadata is beside it, ".json" for ".exr").
  std::string golden;

  // The renderer whose output is stored as the golden.
  scene::RendererKind goldenMaker() const { return command.empty() ? renderer : goldenRenderer; }
  // "<name>.<the golden maker's word>": the golden's key, as in its file name.
  std::string goldenKey() const { return name + "." + scene::rendererKindName(goldenMaker()); }
};

}  // namespace phongdiff::report
