#pragma once
// The signed error map as a picture (docs/pictures.md): red where A is brighter, blue
// where B is, white at 0, over the symmetric range +-max |signed error|.
#include <array>
#include <string>

#include "phongdiff/compare/Colormap.hpp"
#include "phongdiff/compare/ErrorMap.hpp"
#include "phongdiff/compare/Heatmap.hpp"
#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

// A NaN/Inf value in either image: magenta (blue is taken by "B brighter"). Coverage
// mismatches are kMismatchColour and agreeing background kUncoveredColour, as on the
// heatmap.
constexpr unsigned char kSignedNonFiniteColour[3] = {255, 0, 255};

// ColorBrewer's diverging RdBu (11 classes, Cynthia Brewer), piecewise linear between
// its colours: t = -1 #053061 (dark blue), 0 #f7f7f7 (white), +1 #67001f (dark red).
// t is clamped to [-1, 1]; NaN gives +1.
Rgb8 divergingColour(double t);

// From ErrorMap::signedError (hasSignedErrors() must hold). The range R (top of the bar,
// +R red, -R blue) is options.max or else the largest |signed error| of the finite
// pixels covered in both images; a pixel's colour is divergingColour(sign x t(|e|)),
// t as on the heatmap's scale: linear |e| / R, or log with the floor options.min or
// else max(smallest |e| > 0 of those pixels, R / 1e6), |e| at or below it neutral.
// Every pixel covered in both, and uncovered pixels whose backgrounds differ, are
// coloured so (visibility and quantization pixels too: their sign means the same).
// Layout, crop, zoom and marks as renderHeatmap (heatmapLayout(w, h, options));
// options.colormap is not used. `labels` name A and B in the legend.
core::Image renderSignedHeatmap(const ErrorMap& map, const HeatmapOptions& options = {},
                                const std::array<std::string, 2>& labels = {"A", "B"});

// renderSignedHeatmap written with writeImage (atomic; .png expected).
void writeSignedHeatmap(const std::string& path, const ErrorMap& map,
                        const HeatmapOptions& options = {},
                        const std::array<std::string, 2>& labels = {"A", "B"});

}  // namespace phongdiff::compare
