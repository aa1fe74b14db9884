#include "PictureDrawing.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "CvImage.hpp"
#include "ErrorScale.hpp"
#include "phongdiff/compare/Heatmap.hpp"
#include "phongdiff/compare/ScaleBar.hpp"
#include "phongdiff/core/TextFormat.hpp"

namespace phongdiff::compare {

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

}  // namespace

void legendText(cv::Mat& m, const std::string& s, int x, int y, double scale) {
  cv::putText(m, s, cv::Point(x, y), kFont, scale, kLegendTextColour, 1, cv::LINE_AA);
}

void drawScaleBar(cv::Mat& out, int bx, int top, int bottom, const ErrorScale& s,
                  Colormap colormap) {
  constexpr int kBarWidth = 22;
  const auto& table = colormapTable(colormap);
  for (int y = top; y <= bottom; ++y) {
    const double t = static_cast<double>(bottom - y) / (bottom - top);
    out(cv::Rect(bx, y, kBarWidth, 1)).setTo(cv::Scalar(bgr(table[std::lround(t * 255)])));
  }
  cv::rectangle(out, cv::Rect(bx - 1, top - 1, kBarWidth + 2, bottom - top + 3), kLegendTextColour,
                1);
  auto yOf = [&](double v) {
    return bottom - static_cast<int>(std::lround(s.t(v) * (bottom - top)));
  };
  std::vector<double> ticks = s.log ? logTicks(s.lo, s.full) : linearTicks(s.full);
  // The ends of the bar are labelled too, unless a tick label is already close.
  for (double end : {s.log ? s.lo : 0.0, s.full}) {
    const bool clear = std::all_of(ticks.begin(), ticks.end(),
                                   [&](double v) { return std::abs(yOf(v) - yOf(end)) >= 16; });
    if (clear) ticks.push_back(end);
  }
  for (double v : ticks) {
    const int y = yOf(v);
    cv::line(out, cv::Point(bx + kBarWidth, y), cv::Point(bx + kBarWidth + 5, y), kLegendTextColour,
             1);
    legendText(out, formatTick(v), bx + kBarWidth + 9, y + 5);
  }
}

cv::Mat enlarge(const cv::Mat& small, int zoom) {
  cv::Mat out(small.rows * zoom, small.cols * zoom, small.type());
  for (int y = 0; y < out.rows; ++y) {
    const cv::Vec3b* src = small.ptr<cv::Vec3b>(y / zoom);
    cv::Vec3b* dst = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < out.cols; ++x) dst[x] = src[x / zoom];
  }
  return out;
}

cv::Mat regionPicture(const core::Image& image, const PictureRegion& r) {
  const cv::Mat whole = toBgr8(image);
  return enlarge(whole(cv::Rect(r.x, r.y, r.width, r.height)), r.zoom);
}

void drawMarks(cv::Mat& picture, const PictureRegion& r, const std::vector<MarkedPixel>& marks) {
  const int radius = markRadius(r.zoom);
  // Later marks first, so that the first one is drawn on top where rings overlap.
  for (int k = static_cast<int>(marks.size()) - 1; k >= 0; --k) {
    const MarkedPixel& m = marks[k];
    if (m.x < r.x || m.y < r.y || m.x >= r.x + r.width || m.y >= r.y + r.height) continue;
    const cv::Point centre((m.x - r.x) * r.zoom + r.zoom / 2, (m.y - r.y) * r.zoom + r.zoom / 2);
    cv::circle(picture, centre, radius, cv::Scalar(0, 0, 0), 4, cv::LINE_AA);
    cv::circle(picture, centre, radius, cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
    const std::string label = std::to_string(k + 1);
    const cv::Point at(centre.x + radius * 3 / 4 + 2, centre.y - radius * 3 / 4 - 2);
    cv::putText(picture, label, at, kFont, 0.4, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::putText(picture, label, at, kFont, 0.4, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
}

std::string fitText(const std::string& text, int width, double scale) {
  const auto fits = [&](const std::string& s) {
    int baseline = 0;
    return cv::getTextSize(s, kFont, scale, 1, &baseline).width <= width;
  };
  if (fits(text)) return text;
  std::string s = text;
  while (!s.empty() && !fits(s + "...")) s.pop_back();
  return s + "...";
}

std::string cropCaption(const PictureRegion& r) {
  return "crop " + std::to_string(r.x) + "," + std::to_string(r.y) + " " +
         core::sizeText(r.width, r.height) + " x" + std::to_string(r.zoom);
}

}  // namespace phongdiff::compare
