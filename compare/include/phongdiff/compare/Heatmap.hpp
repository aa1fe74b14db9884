#pragma once
// The error map as a picture: colormap + a labelled scale bar on the right
// (docs/metrics.md, "Heatmap").
#include <optional>
#include <string>

#include "phongdiff/compare/Colormap.hpp"
#include "phongdiff/compare/DifferenceClasses.hpp"
#include "phongdiff/compare/ErrorMap.hpp"
#include "phongdiff/compare/PictureRegion.hpp"
#include "phongdiff/compare/WorstPixels.hpp"
#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

struct HeatmapOptions {
  // log10 scale (the default): errors span decades, and on a linear scale a few
  // large ones leave the rest black.
  bool log = true;
  // Full scale (errors above it get the top colour). Default: the largest error of
  // the pixels that are not marked (coverage, visibility, quantization, NaN/Inf have
  // their own colours), or 1 if that is 0.
  std::optional<double> max;
  // Log scale only: the bottom of the scale (errors at or below it get the bottom
  // colour). Default: max(smallest unmarked error > 0, full / 1e6).
  std::optional<double> min;
  Colormap colormap = Colormap::Magma;
  // The region drawn (default: the whole image) and its zoom (default: autoZoom of the
  // region). A crop is a window onto the whole picture: the scale, the legend counts
  // and the marked pixels are those of the whole image.
  std::optional<Crop> crop;
  std::optional<int> zoom;
  int marks = kMarkedPixels;  // how many worstPixels() to circle (0: none)
};

// Where things are in the picture. The region is drawn `zoom` times (nearest
// neighbour) so small images stay readable: image pixel (region.x + x, region.y + y)
// covers output pixels [x*zoom, (x+1)*zoom) x [y*zoom, (y+1)*zoom).
struct HeatmapLayout {
  PictureRegion region;
  int zoom = 1;                     // region.zoom
  int mapWidth = 0, mapHeight = 0;  // region.width * zoom, region.height * zoom
  int panelWidth = 0;               // legend panel to the right of the map
  int width = 0, height = 0;        // map_width + panel_width, max(map_height, kMinHeight)
};
constexpr int kHeatmapPanelWidth = 190;
constexpr int kHeatmapMinHeight = 360;
HeatmapLayout heatmapLayout(const PictureRegion& region);
// The whole width x height image at its autoZoom.
HeatmapLayout heatmapLayout(int width, int height);
// The layout renderHeatmap(map, options) draws (throws as pictureRegion does).
HeatmapLayout heatmapLayout(int width, int height, const HeatmapOptions& options);

// Radius of the ring around a marked pixel in a picture of that zoom: the ring (4 px
// wide with its dark outline) lies outside the pixel, so the pixel keeps its colour,
// and clear of the centres of its 4 neighbours from zoom 20 up.
inline int markRadius(int zoom) {
  return (zoom * 3 + 3) / 4 + 2;
}

// Colours (8-bit RGB) of the marked classes; they take precedence over the colormap,
// in this order: NaN/Inf, coverage, visibility, quantization, uncovered. Shading
// differences (and unflagged pixels of a hand-made map) go through the colormap.
// The options.marks worstPixels() (the first: the largest error covered in both
// images) are circled and numbered (the ring lies outside the pixel).
constexpr unsigned char kNonFiniteColour[3] = {0, 80, 255};  // NaN/Inf: blue
constexpr unsigned char kMismatchColour[3] = {0, 255, 255};  // coverage mismatch: cyan
constexpr unsigned char kVisibilityColour[3] = {0, 255, 0};  // other triangle: green
constexpr unsigned char kUncoveredColour[3] = {40, 40, 40};  // uncovered in both: dark grey
// Over the threshold but anti-aliased (ErrorMap::kAntiAliased), pixelmatch's colour; it comes
// right after NaN/Inf, and has its legend row only when the anti-aliasing test ran.
constexpr unsigned char kAntiAliasedColour[3] = {255, 255, 0};  // yellow
// Quantization: a dim grey ramp, log scale from kQuantizationLow (and below) to
// kHalfStep, grey level kQuantizationGrey[0] .. kQuantizationGrey[1].
constexpr double kQuantizationLow = 1e-7;
constexpr unsigned char kQuantizationGrey[2] = {64, 128};
// The grey level of a quantization error e (8-bit, the same in R, G and B).
unsigned char quantizationGrey(double e);

// RGB picture with alpha 1; values are k / 255 so writing it as PNG is exact.
core::Image renderHeatmap(const ErrorMap& map, const HeatmapOptions& options = {});

// renderHeatmap written with writeImage (atomic; .png expected).
void writeHeatmap(const std::string& path, const ErrorMap& map, const HeatmapOptions& options = {});

}  // namespace phongdiff::compare
