#include "phongdiff/compare/Triptych.hpp"
#include "phongdiff/core/TextFormat.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "CvImage.hpp"
#include "PictureDrawing.hpp"
#include "PixelError.hpp"
#include "TriptychPicture.hpp"
#include "phongdiff/compare/ImageIO.hpp"

namespace phongdiff::compare {

namespace {

constexpr int kMargin = 10;
constexpr int kCaption = 34;  // caption band above the panels
const cv::Scalar kBackground(24, 24, 24);

void caption(cv::Mat& out, const std::string& s, int x, int width) {
  const double scale = 0.6;
  int baseline = 0;
  // Labels come from file names, which can be longer than a small panel is wide.
  const std::string fitted = fitText(s, std::max(width, 40), scale);
  const cv::Size size = cv::getTextSize(fitted, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
  cv::putText(out, fitted, cv::Point(x + std::max(0, (width - size.width) / 2), kCaption - 11),
              cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(235, 235, 235), 1, cv::LINE_AA);
}

}  // namespace

cv::Size triptychSize(int width, int height, const HeatmapOptions& options) {
  const HeatmapLayout l = heatmapLayout(width, height, options);
  return {kMargin * 4 + l.mapWidth * 2 + l.width,
          kCaption + std::max(l.mapHeight, l.height) + kMargin};
}

cv::Mat triptychPicture(const core::Image& a, const core::Image& b, const ErrorMap& map,
                        const std::array<std::string, 3>& labels, const HeatmapOptions& options) {
  requireSameSize(a, b);
  if (map.width != a.width || map.height != a.height)
    throw core::InputError("image sizes differ: " + core::sizeText(a.width, a.height) + " vs " +
                           core::sizeText(map.width, map.height) + " (error map)");
  const HeatmapLayout l = heatmapLayout(a.width, a.height, options);
  const cv::Mat heat = toBgr8(renderHeatmap(map, options));
  const int panelW = l.mapWidth, panelH = l.mapHeight;
  cv::Mat out(triptychSize(a.width, a.height, options), CV_8UC3, kBackground);
  const int xs[3] = {kMargin, kMargin * 2 + panelW, kMargin * 3 + panelW * 2};
  const core::Image* images[2] = {&a, &b};
  // The heatmap's marks on A and B too: where to look in the renders themselves.
  const std::vector<MarkedPixel> marks = worstPixels(map, options.marks);
  for (int i = 0; i < 2; ++i) {
    cv::Mat panel = out(cv::Rect(xs[i], kCaption, panelW, panelH));
    regionPicture(*images[i], l.region).copyTo(panel);
    drawMarks(panel, l.region, marks);
  }
  heat.copyTo(out(cv::Rect(xs[2], kCaption, l.width, l.height)));
  for (int i = 0; i < 3; ++i) caption(out, labels[i], xs[i], panelW);
  return out;
}

core::Image renderTriptych(const core::Image& a, const core::Image& b, const ErrorMap& map,
                           const std::array<std::string, 3>& labels,
                           const HeatmapOptions& options) {
  return fromBgr8(triptychPicture(a, b, map, labels, options));
}

void writeTriptych(const std::string& path, const core::Image& a, const core::Image& b,
                   const ErrorMap& map, const std::array<std::string, 3>& labels,
                   const HeatmapOptions& options) {
  writeBgr8Png(path, triptychPicture(a, b, map, labels, options));
}

}  // namespace phongdiff::compare
