#pragma once
// The picture set of one comparison (docs/pictures.md), written into an output
// directory: what `compare --out` publishes and the HTML report embeds.
#include <array>
#include <string>
#include <vector>

#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/Heatmap.hpp"
#include "phongdiff/core/Image.hpp"
#include "phongdiff/core/OutputDirectory.hpp"

namespace phongdiff::compare {

struct PictureOptions {
  HeatmapOptions heatmap;  // scale, colormap, crop, zoom, marks of every picture
  std::array<std::string, 2> labels = {"A", "B"};  // names of a and b in captions and legends
};

// The names writeComparisonPictures writes, for OutputDirectory's ownNames.
const std::vector<std::string>& comparisonPictureNames();

// Writes into `out` (not committed: the caller may add files, then commits):
//   a.png, b.png      the whole of a and b as 8-bit PNG (round(clamp(v, 0, 1) x 255));
//   heatmap.png       renderHeatmap(c.errors, options.heatmap);
//   signed.png        renderSignedHeatmap(c.errors, options.heatmap, options.labels);
//   summary.png       renderTriptych(a, b, c.errors, {labels, "|A - B|"}, options.heatmap);
//   flip.png          with ꟻLIP: renderFlipMap(*c.flip, *c.metrics.flip, options.heatmap).
// compare --out adds comparison.json (the figures with the verdict) and report.html.
// Sizes of a, b and c.errors must match (InputError); crop and zoom are checked
// before anything is written.
void writeComparisonPictures(const core::OutputDirectory& out, const core::Image& a,
                             const core::Image& b, const Comparison& c,
                             const PictureOptions& options);

}  // namespace phongdiff::compare
