#pragma once
// The triptych as compare draws it, in 8-bit BGR (Triptych.hpp's renderTriptych converts it
// to a core::Image; TriptychGrid keeps it as it is).
#include <array>
#include <opencv2/core.hpp>
#include <string>

#include "phongdiff/compare/ErrorMap.hpp"
#include "phongdiff/compare/Heatmap.hpp"
#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

// Its size for images of width x height (the heatmap's layout: region, zoom, legend).
cv::Size triptychSize(int width, int height, const HeatmapOptions& options);

cv::Mat triptychPicture(const core::Image& a, const core::Image& b, const ErrorMap& map,
                        const std::array<std::string, 3>& labels, const HeatmapOptions& options);

}  // namespace phongdiff::compare
