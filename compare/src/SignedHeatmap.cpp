#include "phongdiff/compare/SignedHeatmap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "CvImage.hpp"
#include "ErrorScale.hpp"
#include "PictureDrawing.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/compare/ScaleBar.hpp"
#include "phongdiff/compare/WorstPixels.hpp"

namespace phongdiff::compare {

namespace {

const cv::Scalar kPanelColour(24, 24, 24);
const cv::Scalar kTextColour(235, 235, 235);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

// ColorBrewer RdBu, 11 classes, from +1 (red) to -1 (blue).
constexpr unsigned char kRdBu[11][3] = {{0x67, 0x00, 0x1f}, {0xb2, 0x18, 0x2b}, {0xd6, 0x60, 0x4d},
                                        {0xf4, 0xa5, 0x82}, {0xfd, 0xdb, 0xc7}, {0xf7, 0xf7, 0xf7},
                                        {0xd1, 0xe5, 0xf0}, {0x92, 0xc5, 0xde}, {0x43, 0x93, 0xc3},
                                        {0x21, 0x66, 0xac}, {0x05, 0x30, 0x61}};

bool inBoth(std::uint8_t f) {
  return (f & ErrorMap::kCoveredA) && (f & ErrorMap::kCoveredB);
}

ErrorScale makeScale(const ErrorMap& map, const HeatmapOptions& o, bool& any) {
  double largest = 0.0, smallest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < map.error.size(); ++i) {
    const std::uint8_t f = flagsAt(map, i);
    if (!inBoth(f) || (f & ErrorMap::kNonFinite)) continue;
    const double e = std::fabs(map.signedError(i));
    if (!std::isfinite(e)) continue;  // a hand-made map; errorMap() flags these
    largest = std::max(largest, e);
    if (e > 0.0) smallest = std::min(smallest, e);
  }
  any = largest > 0.0;
  return errorScaleFor(largest, smallest, o);
}

void text(cv::Mat& m, const std::string& s, int x, int y, double scale = 0.4) {
  cv::putText(m, s, cv::Point(x, y), kFont, scale, kTextColour, 1, cv::LINE_AA);
}

void swatch(cv::Mat& out, int x, int y, const unsigned char (&rgb)[3]) {
  constexpr int kSize = 14;
  out(cv::Rect(x, y, kSize, kSize)).setTo(cv::Scalar(bgr(rgb)));
  cv::rectangle(out, cv::Rect(x, y, kSize, kSize), kTextColour, 1);
}

constexpr int kRowHeight = 19;
constexpr int kLegendRows = 4;  // coverage, NaN/Inf, uncovered, the ring
constexpr int kLegendHeight = 26 + kRowHeight * kLegendRows;

void drawPanel(cv::Mat& out, const HeatmapLayout& l, const ErrorScale& s, bool any,
               const HeatmapOptions& o, const std::array<std::string, 2>& labels, bool cropped) {
  const int x0 = l.mapWidth, w = l.panelWidth - 28;
  out(cv::Rect(x0, 0, l.panelWidth, l.height)).setTo(kPanelColour);
  text(out, "A - B (signed)", x0 + 14, 22, 0.6);
  text(out,
       any || o.max ? std::string(s.log ? "log" : "linear") + ", +-" + formatTick(s.full)
                    : std::string("no diffs in both"),
       x0 + 14, 42);
  text(out, fitText("red: " + labels[0] + " brighter", w, 0.4), x0 + 14, 58);
  text(out, fitText("blue: " + labels[1] + " brighter", w, 0.4), x0 + 14, 74);
  int top = 92;
  if (cropped) {
    const PictureRegion& r = l.region;
    text(out, cropCaption(r), x0 + 14, 90);
    top += 16;
  }
  // Bar: top = +R, middle = 0, bottom = -R.
  const int bx = x0 + 16, bw = 22, bottom = l.height - kLegendHeight;
  const double half = (bottom - top) / 2.0, mid = top + half;
  for (int y = top; y <= bottom; ++y)
    out(cv::Rect(bx, y, bw, 1)).setTo(cv::Scalar(bgr(divergingColour((mid - y) / half))));
  cv::rectangle(out, cv::Rect(bx - 1, top - 1, bw + 2, bottom - top + 3), kTextColour, 1);
  const auto yOf = [&](double v) {
    const double t = v == 0.0 ? 0.0 : std::copysign(s.t(std::fabs(v)), v);
    return static_cast<int>(std::lround(mid - t * half));
  };
  // 0 (on a log scale: |e| at or below the floor) in the middle and the ends +-R first,
  // then the magnitude scale's ticks mirrored, the largest first, each only when its
  // label stays 14 px from those drawn: half a bar has room for a few labels only.
  std::vector<double> magnitudes = s.log ? logTicks(s.lo, s.full) : linearTicks(s.full);
  std::sort(magnitudes.rbegin(), magnitudes.rend());
  std::vector<double> ticks = {0.0, s.full, -s.full};
  for (double v : magnitudes)
    if (v > 0.0) ticks.insert(ticks.end(), {v, -v});
  std::vector<int> drawn;
  for (double v : ticks) {
    const int y = yOf(v);
    if (std::any_of(drawn.begin(), drawn.end(), [&](int d) { return std::abs(d - y) < 14; }))
      continue;
    drawn.push_back(y);
    cv::line(out, cv::Point(bx + bw, y), cv::Point(bx + bw + 5, y), kTextColour, 1);
    std::string label = formatTick(v);
    if (v > 0.0) label.insert(label.begin(), '+');
    text(out, label, bx + bw + 9, y + 5, 0.42);
  }
  const char* names[3] = {"coverage", "NaN/Inf", "uncovered"};
  const unsigned char(*colours[3])[3] = {&kMismatchColour, &kSignedNonFiniteColour,
                                         &kUncoveredColour};
  for (int i = 0; i < 3; ++i) {
    const int y = bottom + 26 + kRowHeight * i;
    swatch(out, bx, y - 11, *colours[i]);
    text(out, names[i], bx + 22, y);
  }
  const int y = bottom + 26 + kRowHeight * 3;
  cv::circle(out, cv::Point(bx + 7, y - 4), 6, cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
  text(out, "worst, in both", bx + 22, y);
}

}  // namespace

Rgb8 divergingColour(double t) {
  if (std::isnan(t)) t = 1.0;
  // Position along the table from its red end (index 0) to its blue end (index 10).
  const double u = (1.0 - std::clamp(t, -1.0, 1.0)) * 5.0;
  const int i = std::min(static_cast<int>(u), 9);
  const double f = u - i;
  const auto mix = [&](int c) {
    return static_cast<unsigned char>(
        std::lround(kRdBu[i][c] + f * (kRdBu[i + 1][c] - kRdBu[i][c])));
  };
  return {mix(0), mix(1), mix(2)};
}

namespace {

cv::Mat signedHeatmapPicture(const ErrorMap& map, const HeatmapOptions& options,
                             const std::array<std::string, 2>& labels) {
  const std::size_t n = static_cast<std::size_t>(std::max(map.width, 0)) * std::max(map.height, 0);
  if (map.width < 0 || map.height < 0 || map.error.size() != n || !map.hasSignedErrors())
    throw std::invalid_argument(
        "renderSignedHeatmap: error size does not match width x height, or no signed errors");
  const HeatmapLayout l = heatmapLayout(map.width, map.height, options);
  const PictureRegion& r = l.region;
  bool any = false;
  const ErrorScale s = makeScale(map, options, any);
  cv::Mat out(l.height, l.width, CV_8UC3, kPanelColour);
  cv::Mat small(r.height, r.width, CV_8UC3);
  for (int y = r.y; y < r.y + r.height; ++y) {
    for (int x = r.x; x < r.x + r.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * map.width + x;
      const std::uint8_t f = flagsAt(map, i);
      const bool a = f & ErrorMap::kCoveredA, b = f & ErrorMap::kCoveredB;
      const double e = map.signedError(i);
      cv::Vec3b c;
      if (f & ErrorMap::kNonFinite) {
        c = bgr(kSignedNonFiniteColour);
      } else if (a != b) {
        c = bgr(kMismatchColour);
      } else if (!a && e == 0.0) {
        c = bgr(kUncoveredColour);
      } else {
        c = bgr(divergingColour(e == 0.0 ? 0.0 : std::copysign(s.t(std::fabs(e)), e)));
      }
      small.at<cv::Vec3b>(y - r.y, x - r.x) = c;
    }
  }
  if (r.width > 0 && r.height > 0) {
    cv::Mat picture = out(cv::Rect(0, 0, l.mapWidth, l.mapHeight));
    enlarge(small, r.zoom).copyTo(picture);
    drawMarks(picture, r, worstPixels(map, options.marks));
  }
  const bool cropped = r.x != 0 || r.y != 0 || r.width != map.width || r.height != map.height;
  drawPanel(out, l, s, any, options, labels, cropped);
  return out;
}

}  // namespace

core::Image renderSignedHeatmap(const ErrorMap& map, const HeatmapOptions& options,
                                const std::array<std::string, 2>& labels) {
  return fromBgr8(signedHeatmapPicture(map, options, labels));
}

void writeSignedHeatmap(const std::string& path, const ErrorMap& map, const HeatmapOptions& options,
                        const std::array<std::string, 2>& labels) {
  writeBgr8Png(path, signedHeatmapPicture(map, options, labels));
}

}  // namespace phongdiff::compare
