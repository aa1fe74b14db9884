#pragma once
// The ꟻLIP map for people and for programs (docs/flip.md, "Pictures"): the error through the
// magma colour map with a scale bar 0 .. 1, laid out as the heatmap is (same size, zoom and
// crop), and the raw values as a one-channel float EXR.
#include <string>

#include "phongdiff/compare/Flip.hpp"
#include "phongdiff/compare/Heatmap.hpp"
#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

// RGB picture with alpha 1, values k / 255. Of `options` only crop and zoom are used: the
// colour map is magma and the scale linear from 0 to 1, as ꟻLIP's maps are. Throws as
// heatmapLayout does for a crop outside the image.
core::Image renderFlipMap(const FlipMap& map, const FlipFigures& figures,
                          const HeatmapOptions& options = {});

// renderFlipMap written as an 8-bit RGB PNG, atomically.
void writeFlipMap(const std::string& path, const FlipMap& map, const FlipFigures& figures,
                  const HeatmapOptions& options = {});

// The map's values as an EXR of one 32-bit float channel "Y" (ZIP), atomically; readImage
// reads it back as a grey image. Throws core::InputError when the file cannot be written.
void writeFlipValues(const std::string& path, const FlipMap& map);

}  // namespace phongdiff::compare
