#pragma once
// The OpenCV side of compare: EXR switched on, and our RGBA <-> OpenCV BGR(A).
// Both have row 0 at the top, so only the channel order changes.
#include <opencv2/core.hpp>
#include <string>

#include "phongdiff/scene/Image.hpp"

namespace phongdiff::compare {

// OpenCV 4.x refuses EXR unless OPENCV_IO_ENABLE_OPENEXR is set; it reads the
// variable once, at its first EXR use, so this must run before any imgcodecs call.
// Throws std::runtime_error if this OpenCV was built without OpenEXR.
void enableOpenExr();

// scene::Image (RGBA float) -> CV_8UC3 BGR, round(clamp(v, 0, 1) * 255), NaN -> 0.
cv::Mat toBgr8(const scene::Image& image);
// CV_8UC3 BGR -> scene::Image with values k / 255 and alpha 1.
scene::Image fromBgr8(const cv::Mat& bgr);

// "512x256", as error messages print sizes.
std::string sizeText(int width, int height);

}  // namespace phongdiff::compare
