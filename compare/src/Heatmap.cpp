#include "phongdiff/compare/Heatmap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "CvImage.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/compare/ScaleBar.hpp"

namespace phongdiff::compare {

namespace {

constexpr int kColormap = cv::COLORMAP_MAGMA;
const cv::Scalar kPanelColour(24, 24, 24);
const cv::Scalar kTextColour(235, 235, 235);
const cv::Scalar kRingColour(255, 255, 255);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

cv::Vec3b bgr(const unsigned char (&rgb)[3]) {
  return cv::Vec3b(rgb[2], rgb[1], rgb[0]);
}

const std::vector<cv::Vec3b>& lut() {
  static const std::vector<cv::Vec3b> table = [] {
    cv::Mat ramp(256, 1, CV_8UC1), colours;
    for (int i = 0; i < 256; ++i) ramp.at<unsigned char>(i) = static_cast<unsigned char>(i);
    cv::applyColorMap(ramp, colours, kColormap);
    std::vector<cv::Vec3b> t(256);
    for (int i = 0; i < 256; ++i) t[i] = colours.at<cv::Vec3b>(i);
    return t;
  }();
  return table;
}

// Position of an error on the scale, 0 (bottom) .. 1 (full scale, also above it).
struct Scale {
  bool log = false;
  double lo = 0.0, full = 1.0;
  double t(double e) const {
    if (std::isnan(e)) return 1.0;  // only in a hand-made map; errorMap() gives 1 already
    if (!log) return std::clamp(e / full, 0.0, 1.0);
    if (e <= lo) return 0.0;
    return std::clamp(std::log10(e / lo) / std::log10(full / lo), 0.0, 1.0);
  }
};

// An ErrorMap built by hand may have no flags: then nothing is marked.
std::uint8_t flagsAt(const ErrorMap& map, std::size_t i) {
  return i < map.flags.size() ? map.flags[i] : ErrorMap::kCoveredA | ErrorMap::kCoveredB;
}

// Mismatch and NaN/Inf pixels have their own colours; leaving them out of the
// automatic range keeps a few silhouette pixels from flattening the whole map.
bool marked(std::uint8_t f) {
  const bool a = f & ErrorMap::kCoveredA, b = f & ErrorMap::kCoveredB;
  return (f & ErrorMap::kNonFinite) || a != b;
}

Scale makeScale(const ErrorMap& map, const HeatmapOptions& o) {
  double largest = 0.0, smallest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < map.error.size(); ++i) {
    if (marked(flagsAt(map, i))) continue;
    const double e = map.error[i];
    largest = std::max(largest, e);
    if (e > 0.0) smallest = std::min(smallest, e);
  }
  Scale s;
  s.log = o.log;
  s.full = o.max.value_or(largest);
  if (!(s.full > 0.0) || !std::isfinite(s.full)) s.full = 1.0;
  if (s.log) {
    s.lo = o.min.value_or(std::max(std::min(smallest, s.full), s.full * 1e-6));
    if (!(s.lo > 0.0) || s.lo >= s.full) s.lo = s.full / 10.0;
  }
  return s;
}

void text(cv::Mat& m, const std::string& s, int x, int y, double scale = 0.45) {
  cv::putText(m, s, cv::Point(x, y), kFont, scale, kTextColour, 1, cv::LINE_AA);
}

void drawPanel(cv::Mat& out, const HeatmapLayout& l, const Scale& s, double max_error,
               const long (&counts)[3]) {
  const int x0 = l.map_width;
  out(cv::Rect(x0, 0, l.panel_width, l.height)).setTo(kPanelColour);
  text(out, "|error|", x0 + 14, 22, 0.6);
  text(out, std::string(s.log ? "log" : "linear") + ", full " + formatTick(s.full), x0 + 14, 42,
       0.4);
  text(out, "max " + formatTick(max_error), x0 + 14, 58, 0.4);
  // Bar: top = full scale, bottom = 0 (linear) or lo (log).
  const int bx = x0 + 16, bw = 22, top = 76, bottom = l.height - 106;
  const auto& colours = lut();
  for (int y = top; y <= bottom; ++y) {
    const double t = static_cast<double>(bottom - y) / (bottom - top);
    out(cv::Rect(bx, y, bw, 1)).setTo(cv::Scalar(colours[std::lround(t * 255)]));
  }
  cv::rectangle(out, cv::Rect(bx - 1, top - 1, bw + 2, bottom - top + 3), kTextColour, 1);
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
    cv::line(out, cv::Point(bx + bw, y), cv::Point(bx + bw + 5, y), kTextColour, 1);
    text(out, formatTick(v), bx + bw + 9, y + 5);
  }
  // Legend of the marked classes, with how many pixels each has.
  const unsigned char* swatch[3] = {kMismatchColour, kUncoveredColour, kNonFiniteColour};
  const char* name[3] = {"cov. mismatch", "uncovered", "NaN/Inf"};
  for (int i = 0; i < 3; ++i) {
    const int y = bottom + 22 + 20 * i;
    const cv::Scalar c(swatch[i][2], swatch[i][1], swatch[i][0]);
    cv::rectangle(out, cv::Rect(bx, y - 11, 14, 14), c, cv::FILLED);
    cv::rectangle(out, cv::Rect(bx, y - 11, 14, 14), kTextColour, 1);
    text(out, std::string(name[i]) + " " + std::to_string(counts[i]), bx + 22, y, 0.4);
  }
  const int y = bottom + 82;
  cv::circle(out, cv::Point(bx + 7, y - 4), 6, kRingColour, 1, cv::LINE_AA);
  text(out, "largest error", bx + 22, y, 0.4);
}

// A ring around the pixel with the largest unmarked error, which is often a lone
// pixel too small to see; it stays outside the pixel so its colour is kept.
void drawRing(cv::Mat& out, const HeatmapLayout& l, int x, int y) {
  const int radius = (l.zoom * 3 + 3) / 4 + 4;
  const cv::Point centre(x * l.zoom + l.zoom / 2, y * l.zoom + l.zoom / 2);
  cv::Mat map = out(cv::Rect(0, 0, l.map_width, l.map_height));
  cv::circle(map, centre, radius, kRingColour, 2, cv::LINE_AA);
}

}  // namespace

HeatmapLayout heatmapLayout(int width, int height) {
  HeatmapLayout l;
  l.zoom = std::max(1, 256 / std::max({width, height, 1}));
  l.map_width = width * l.zoom;
  l.map_height = height * l.zoom;
  l.panel_width = kHeatmapPanelWidth;
  l.width = l.map_width + l.panel_width;
  l.height = std::max(l.map_height, kHeatmapMinHeight);
  return l;
}

scene::Image renderHeatmap(const ErrorMap& map, const HeatmapOptions& options) {
  if (map.width < 0 || map.height < 0 ||
      map.error.size() != static_cast<std::size_t>(map.width) * map.height)
    throw std::invalid_argument("renderHeatmap: error size does not match width x height");
  const HeatmapLayout l = heatmapLayout(map.width, map.height);
  const Scale s = makeScale(map, options);
  cv::Mat out(l.height, l.width, CV_8UC3, kPanelColour);
  cv::Mat small(map.height, map.width, CV_8UC3);
  long counts[3] = {0, 0, 0};  // mismatch, uncovered, non-finite
  float largest = 0.0f;
  int largest_x = -1, largest_y = -1;
  const auto& colours = lut();
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * map.width + x;
      const std::uint8_t f = flagsAt(map, i);
      const bool a = f & ErrorMap::kCoveredA, b = f & ErrorMap::kCoveredB;
      cv::Vec3b c = colours[std::lround(s.t(map.error[i]) * 255)];
      if (!marked(f) && map.error[i] > largest) {
        largest = map.error[i];
        largest_x = x;
        largest_y = y;
      }
      if (f & ErrorMap::kNonFinite) {
        c = bgr(kNonFiniteColour);
        ++counts[2];
      } else if (a != b) {
        c = bgr(kMismatchColour);
        ++counts[0];
      } else if (!a && map.error[i] == 0.0f) {
        // Background in both that agrees: dark, so the object stands out.
        c = bgr(kUncoveredColour);
        ++counts[1];
      }
      small.at<cv::Vec3b>(y, x) = c;
    }
  }
  if (map.width > 0 && map.height > 0) {
    cv::Mat zoomed;
    cv::resize(small, zoomed, cv::Size(l.map_width, l.map_height), 0, 0, cv::INTER_NEAREST);
    zoomed.copyTo(out(cv::Rect(0, 0, l.map_width, l.map_height)));
  }
  if (largest_x >= 0) drawRing(out, l, largest_x, largest_y);
  drawPanel(out, l, s, map.maxError(), counts);
  return fromBgr8(out);
}

void writeHeatmap(const std::string& path, const ErrorMap& map, const HeatmapOptions& options) {
  writeImage(path, renderHeatmap(map, options));
}

}  // namespace phongdiff::compare
