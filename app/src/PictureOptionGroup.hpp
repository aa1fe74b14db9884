#pragma once
// The picture options of compare and check (docs/cli.md): --colormap, --scale,
// --crop, --zoom, turned into compare::HeatmapOptions.
#include <string>

#include <CLI/CLI.hpp>

#include "phongdiff/compare/Heatmap.hpp"

namespace phongdiff::app {

class PictureOptionGroup {
 public:
  void addTo(CLI::App& cmd);
  // After the parse; throws core::InputError naming the option. Whether the crop lies
  // inside the image is known only with the image: compare::pictureRegion checks it.
  compare::HeatmapOptions options() const;

 private:
  std::string colormap_ = "magma", scale_ = "log", crop_;
  int zoom_ = 0;
  CLI::Option* cropOption_ = nullptr;
  CLI::Option* zoomOption_ = nullptr;
};

// "X,Y,W,H": X, Y >= 0, W, H >= 1.
compare::Crop parseCrop(const std::string& s);

}  // namespace phongdiff::app
