#pragma once
// Drawing shared by the heatmap, the signed heatmap and the strip (OpenCV, BGR).
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "phongdiff/compare/Colormap.hpp"
#include "phongdiff/compare/ErrorMap.hpp"
#include "phongdiff/compare/PictureRegion.hpp"
#include "phongdiff/compare/WorstPixels.hpp"
#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

struct ErrorScale;

// The legend panels' colours (BGR) and their text: Hershey simplex, anti-aliased.
inline const cv::Scalar kLegendPanelColour(24, 24, 24);
inline const cv::Scalar kLegendTextColour(235, 235, 235);
void legendText(cv::Mat& m, const std::string& s, int x, int y, double scale = 0.45);

// A vertical colour bar at x with its frame, from `top` (full scale) to `bottom` (0, or lo on a
// log scale), 22 pixels wide, with tick marks and labels on its right.
void drawScaleBar(cv::Mat& out, int x, int top, int bottom, const ErrorScale& scale,
                  Colormap colormap);

inline cv::Vec3b bgr(const Rgb8& c) {
  return cv::Vec3b(c.b, c.g, c.r);
}
inline cv::Vec3b bgr(const unsigned char (&rgb)[3]) {
  return cv::Vec3b(rgb[2], rgb[1], rgb[0]);
}

// The flags of pixel i; an ErrorMap built by hand may have none: then nothing is marked
// (every pixel counts as covered in both).
inline std::uint8_t flagsAt(const ErrorMap& map, std::size_t i) {
  return i < map.flags.size() ? map.flags[i] : ErrorMap::kCoveredA | ErrorMap::kCoveredB;
}

// Each pixel of `small` as zoom x zoom pixels (exact replication, no interpolation).
cv::Mat enlarge(const cv::Mat& small, int zoom);

// The region of `image` as an 8-bit BGR picture (as its PNG would look), enlarged.
cv::Mat regionPicture(const core::Image& image, const PictureRegion& r);

// Rings around the marked pixels that lie in the region, numbered 1.. in order (the
// first, the largest error, drawn on top). White with a dark outline, to be seen on
// any background. `picture` is the enlarged region (drawing is clipped to it).
void drawMarks(cv::Mat& picture, const PictureRegion& r, const std::vector<MarkedPixel>& marks);

// "crop X,Y WxH xK": a legend's line for a picture of part of the image.
std::string cropCaption(const PictureRegion& r);

// `text` cut to fit `width` pixels at `scale` ("..." at the end when cut).
std::string fitText(const std::string& text, int width, double scale);

}  // namespace phongdiff::compare
