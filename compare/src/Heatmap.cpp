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
  bool fixed_full = false;  // HeatmapOptions::max given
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

// Every class but shading has its own colour; leaving them out of the automatic
// range keeps a few silhouette pixels from flattening the whole map.
bool marked(std::uint8_t f) {
  const bool a = f & ErrorMap::kCoveredA, b = f & ErrorMap::kCoveredB;
  return (f & (ErrorMap::kNonFinite | ErrorMap::kVisibility | ErrorMap::kQuantization)) || a != b;
}

// Rows of the legend, in the order drawn.
enum Row {
  kRowCoverage,
  kRowVisibility,
  kRowShading,
  kRowQuantization,
  kRowNonFinite,
  kRowUncovered
};
constexpr int kRows = 6;
constexpr int kRowHeight = 19;
constexpr int kLegendHeight = 26 + kRowHeight * (kRows + 1);  // the rows and the ring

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
  s.fixed_full = o.max.has_value();
  if (!(s.full > 0.0) || !std::isfinite(s.full)) s.full = 1.0;
  if (s.log) {
    s.lo = o.min.value_or(std::max(std::min(smallest, s.full), s.full * 1e-6));
    // Nothing to scale (no shading pixel): show the range shading pixels would take,
    // half an 8-bit step up to 1, rather than an arbitrary decade.
    if (!(s.lo > 0.0) || s.lo >= s.full) s.lo = largest > 0.0 ? s.full / 10.0 : kHalfStep;
  }
  return s;
}

void text(cv::Mat& m, const std::string& s, int x, int y, double scale = 0.45) {
  cv::putText(m, s, cv::Point(x, y), kFont, scale, kTextColour, 1, cv::LINE_AA);
}

// A swatch: one colour, or (colours.size() > 1) a left-to-right ramp.
void swatch(cv::Mat& out, int x, int y, const std::vector<cv::Vec3b>& colours) {
  constexpr int kSize = 14;
  for (int i = 0; i < kSize; ++i) {
    const cv::Vec3b c = colours[colours.size() * i / kSize];
    out(cv::Rect(x + i, y, 1, kSize)).setTo(cv::Scalar(c));
  }
  cv::rectangle(out, cv::Rect(x, y, kSize, kSize), kTextColour, 1);
}

void drawPanel(cv::Mat& out, const HeatmapLayout& l, const Scale& s, double max_error, bool ids,
               const long (&counts)[kRows]) {
  const int x0 = l.map_width;
  out(cv::Rect(x0, 0, l.panel_width, l.height)).setTo(kPanelColour);
  text(out, "|error|", x0 + 14, 22, 0.6);
  // Without shading differences the bar has nothing to show; say so rather than a made-up range.
  const std::string range =
      counts[kRowShading] > 0 || s.fixed_full
          ? std::string(s.log ? "log" : "linear") + ", full " + formatTick(s.full)
          : std::string("no shading diffs");
  text(out, range, x0 + 14, 42, 0.4);
  text(out, "max " + formatTick(max_error), x0 + 14, 58, 0.4);
  // Bar: top = full scale, bottom = 0 (linear) or lo (log).
  const int bx = x0 + 16, bw = 22, top = 76, bottom = l.height - kLegendHeight;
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
  // Legend: every class with how many pixels it has.
  std::vector<cv::Vec3b> grey;
  for (int g = kQuantizationGrey[0]; g <= kQuantizationGrey[1]; ++g) grey.emplace_back(g, g, g);
  const std::vector<cv::Vec3b> swatches[kRows] = {
      {bgr(kMismatchColour)},  {bgr(kVisibilityColour)}, colours, grey,
      {bgr(kNonFiniteColour)}, {bgr(kUncoveredColour)}};
  const char* name[kRows] = {"coverage",     "visibility", "shading",
                             "quantization", "NaN/Inf",    "uncovered"};
  for (int i = 0; i < kRows; ++i) {
    const int y = bottom + 26 + kRowHeight * i;
    swatch(out, bx, y - 11, swatches[i]);
    const std::string count =
        i == kRowVisibility && !ids ? std::string("n/a (no ids)") : std::to_string(counts[i]);
    text(out, std::string(name[i]) + " " + count, bx + 22, y, 0.4);
  }
  const int y = bottom + 26 + kRowHeight * kRows;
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

unsigned char quantizationGrey(double e) {
  const double t =
      e <= kQuantizationLow
          ? 0.0
          : std::clamp(std::log10(e / kQuantizationLow) / std::log10(kHalfStep / kQuantizationLow),
                       0.0, 1.0);
  return static_cast<unsigned char>(kQuantizationGrey[0] +
                                    std::lround(t * (kQuantizationGrey[1] - kQuantizationGrey[0])));
}

scene::Image renderHeatmap(const ErrorMap& map, const HeatmapOptions& options) {
  if (map.width < 0 || map.height < 0 ||
      map.error.size() != static_cast<std::size_t>(map.width) * map.height)
    throw std::invalid_argument("renderHeatmap: error size does not match width x height");
  const HeatmapLayout l = heatmapLayout(map.width, map.height);
  const Scale s = makeScale(map, options);
  cv::Mat out(l.height, l.width, CV_8UC3, kPanelColour);
  cv::Mat small(map.height, map.width, CV_8UC3);
  long counts[kRows] = {};
  // The ring goes to the largest colormapped error, else to the largest quantization one.
  float largest[2] = {0.0f, 0.0f};
  int largest_x[2] = {-1, -1}, largest_y[2] = {-1, -1};
  const auto& colours = lut();
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * map.width + x;
      const std::uint8_t f = flagsAt(map, i);
      const bool a = f & ErrorMap::kCoveredA, b = f & ErrorMap::kCoveredB;
      const float e = map.error[i];
      cv::Vec3b c = colours[std::lround(s.t(e) * 255)];
      const bool quantization = f & ErrorMap::kQuantization;
      const int kind = quantization ? 1 : 0;
      if ((!marked(f) || quantization) && e > largest[kind]) {
        largest[kind] = e;
        largest_x[kind] = x;
        largest_y[kind] = y;
      }
      if (f & ErrorMap::kNonFinite) {
        c = bgr(kNonFiniteColour);
        ++counts[kRowNonFinite];
      } else if (a != b) {
        c = bgr(kMismatchColour);
        ++counts[kRowCoverage];
      } else if (f & ErrorMap::kVisibility) {
        c = bgr(kVisibilityColour);
        ++counts[kRowVisibility];
      } else if (quantization) {
        const unsigned char g = quantizationGrey(e);
        c = cv::Vec3b(g, g, g);
        ++counts[kRowQuantization];
      } else if (!a && e == 0.0f) {
        // Background in both that agrees: dark, so the object stands out.
        c = bgr(kUncoveredColour);
        ++counts[kRowUncovered];
      } else if (a && e > 0.0f) {
        ++counts[kRowShading];
      }
      small.at<cv::Vec3b>(y, x) = c;
    }
  }
  if (map.width > 0 && map.height > 0) {
    cv::Mat zoomed;
    cv::resize(small, zoomed, cv::Size(l.map_width, l.map_height), 0, 0, cv::INTER_NEAREST);
    zoomed.copyTo(out(cv::Rect(0, 0, l.map_width, l.map_height)));
  }
  const int ring = largest_x[0] >= 0 ? 0 : 1;
  if (largest_x[ring] >= 0) drawRing(out, l, largest_x[ring], largest_y[ring]);
  drawPanel(out, l, s, map.maxError(), map.ids, counts);
  return fromBgr8(out);
}

void writeHeatmap(const std::string& path, const ErrorMap& map, const HeatmapOptions& options) {
  writeImage(path, renderHeatmap(map, options));
}

}  // namespace phongdiff::compare
