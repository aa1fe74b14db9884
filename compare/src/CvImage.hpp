#pragma once
// The OpenCV side of compare (drawing heatmaps and triptychs; libpng encodes them): our RGBA
// <-> OpenCV BGR.
// Both have row 0 at the top, so only the channel order changes.
#include <opencv2/core.hpp>
#include <string>

#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

// core::Image (RGBA float) -> CV_8UC3 BGR, round(clamp(v, 0, 1) * 255), NaN -> 0.
cv::Mat toBgr8(const core::Image& image);
// CV_8UC3 BGR -> core::Image with values k / 255 and alpha 1.
core::Image fromBgr8(const cv::Mat& bgr);

// Writes a CV_8UC3 BGR picture as an 8-bit RGB PNG, atomically (as writeImage does): the
// pictures are drawn in 8 bits, so they are encoded as they are, without a float copy.
void writeBgr8Png(const std::string& path, const cv::Mat& bgr);

}  // namespace phongdiff::compare
