#pragma once
// `compare A --scene SCENE`: the second image is rendered by phongdiff itself, at A's
// size and with triangle ids, instead of read from a file (docs/cli.md).
#include <string>
#include <utility>
#include <vector>

#include "RenderArgs.hpp"
#include "phongdiff/core/Image.hpp"

namespace phongdiff::app {

struct ReferenceImage {
  core::Image image;
  std::string description;                                      // the renderer's
  std::vector<std::pair<std::string, std::string>> provenance;  // GL: platform, device
};

// Renders `args.scene` ("" for the built-in default scene) with `args.renderer` and
// `args.options` at width x height, the size of the image `imagePath` it is compared
// with. `args.size`, when given, must be that size: otherwise core::InputError naming
// both. The render's memory is checked against --max-memory first (with the image
// already held).
ReferenceImage renderReference(const RenderArgs& args, int width, int height,
                               const std::string& imagePath);

// How compare names the reference in its output: "gl render of default" or of the file.
std::string referenceName(const RenderArgs& args);

}  // namespace phongdiff::app
