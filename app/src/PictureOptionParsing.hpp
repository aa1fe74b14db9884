#pragma once
// The picture options of compare and check (docs/cli.md): --colormap, --scale,
// --crop, --zoom, turned into compare::HeatmapOptions.
#include <string>

#include <CLI/CLI.hpp>

#include "phongdiff/compare/Heatmap.hpp"

namespace phongdiff::app {

struct PictureWords {
  std::string colormap = "magma", scale = "log", crop;
  int zoom = 0;
  CLI::Option* cropOption = nullptr;
  CLI::Option* zoomOption = nullptr;
};

void addPictureOptions(CLI::App& cmd, PictureWords& w);

// Throws core::InputError naming the option. Whether the crop lies inside the image
// is known only with the image: compare::pictureRegion checks it.
compare::HeatmapOptions applyPictureWords(const PictureWords& w);

// "X,Y,W,H": X, Y >= 0, W, H >= 1.
compare::Crop parseCrop(const std::string& s);

}  // namespace phongdiff::app
