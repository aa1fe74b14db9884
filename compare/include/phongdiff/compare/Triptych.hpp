#pragma once
// A strip "A | B | heatmap" with captions, for the README picture.
#include <array>
#include <string>

#include "phongdiff/compare/ErrorMap.hpp"
#include "phongdiff/compare/Heatmap.hpp"
#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

// a and b are shown as their PNG would be (RGB clamped to [0, 1]), with the region,
// zoom and marks of the third panel, renderHeatmap(map, options). Labels too long for a
// panel are cut ("..."). Sizes of a, b and map must match (InputError).
core::Image renderTriptych(const core::Image& a, const core::Image& b, const ErrorMap& map,
                           const std::array<std::string, 3>& labels = {"A", "B", "|A - B|"},
                           const HeatmapOptions& options = {});

void writeTriptych(const std::string& path, const core::Image& a, const core::Image& b,
                   const ErrorMap& map,
                   const std::array<std::string, 3>& labels = {"A", "B", "|A - B|"},
                   const HeatmapOptions& options = {});

}  // namespace phongdiff::compare
