#include "phongdiff/compare/Heatmap.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "CvImage.hpp"
#include "ErrorScale.hpp"
#include "HugePages.hpp"
#include "PictureDrawing.hpp"
#include "ScaleIndex.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/compare/ScaleBar.hpp"
#include "phongdiff/core/ParallelBands.hpp"

namespace phongdiff::compare {

namespace {

const cv::Scalar& kPanelColour = kLegendPanelColour;
const cv::Scalar& kTextColour = kLegendTextColour;
const cv::Scalar kRingColour(255, 255, 255);

// The scale and whether its top was given (HeatmapOptions::max).
struct Scale : ErrorScale {
  bool fixedFull = false;
};

// Every class but shading has its own colour; leaving them out of the automatic
// range keeps a few silhouette pixels from flattening the whole map.
bool marked(std::uint8_t f) {
  const bool a = f & ErrorMap::kCoveredA, b = f & ErrorMap::kCoveredB;
  return (f & (ErrorMap::kNonFinite | ErrorMap::kVisibility | ErrorMap::kQuantization |
               ErrorMap::kAntiAliased)) ||
         a != b;
}

// Rows of the legend, in the order drawn.
enum Row {
  kRowCoverage,
  kRowVisibility,
  kRowShading,
  kRowQuantization,
  kRowNonFinite,
  kRowUncovered,
  kRowAntiAliased  // only when the anti-aliasing test ran
};
constexpr int kRows = 7;
constexpr int kRowHeight = 19;
// The rows and the ring; `rows` is kRows, or kRows - 1 without the anti-aliased row.
constexpr int legendHeight(int rows) {
  return 26 + kRowHeight * (rows + 1);
}

// The automatic range in row bands on every core: the largest error and the smallest non-zero
// one of the pixels not marked (a max and a min: the same whatever the split).
Scale makeScale(const ErrorMap& map, const HeatmapOptions& o, int bandRows) {
  const int bands = (map.height + bandRows - 1) / bandRows;
  struct Range {
    double largest = 0.0, smallest = std::numeric_limits<double>::infinity();
  };
  std::vector<Range> ranges(static_cast<std::size_t>(bands));
  core::forEachBand(bands, [&](int band) {
    Range& r = ranges[static_cast<std::size_t>(band)];
    const std::size_t end =
        static_cast<std::size_t>(std::min(map.height, (band + 1) * bandRows)) * map.width;
    for (std::size_t i = static_cast<std::size_t>(band) * bandRows * map.width; i < end; ++i) {
      if (marked(flagsAt(map, i))) continue;
      const double e = map.error[i];
      r.largest = std::max(r.largest, e);
      if (e > 0.0) r.smallest = std::min(r.smallest, e);
    }
  });
  Range all;
  for (const Range& r : ranges) {
    all.largest = std::max(all.largest, r.largest);
    all.smallest = std::min(all.smallest, r.smallest);
  }
  Scale s{errorScaleFor(all.largest, all.smallest, o)};
  s.fixedFull = o.max.has_value();
  return s;
}

void text(cv::Mat& m, const std::string& s, int x, int y, double scale = 0.45) {
  legendText(m, s, x, y, scale);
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

void drawPanel(cv::Mat& out, const HeatmapLayout& l, const Scale& s, Colormap colormap,
               double maxError, bool ids, bool aa, const long (&counts)[kRows], int marks,
               bool cropped) {
  const int rows = aa ? kRows : kRows - 1;
  const int legend = legendHeight(rows);
  const PictureRegion& r = l.region;
  const int x0 = l.mapWidth;
  out(cv::Rect(x0, 0, l.panelWidth, l.height)).setTo(kPanelColour);
  text(out, "|error|", x0 + 14, 22, 0.6);
  // Without shading differences the bar has nothing to show; say so rather than a made-up range.
  const std::string range =
      counts[kRowShading] > 0 || s.fixedFull
          ? std::string(s.log ? "log" : "linear") + ", full " + formatTick(s.full)
          : std::string("no shading diffs");
  text(out, range, x0 + 14, 42, 0.4);
  text(out, "max " + formatTick(maxError), x0 + 14, 58, 0.4);
  // A crop says where it is; its scale, counts and marks are the whole image's.
  int top = 76;
  if (cropped) {
    text(out, cropCaption(r), x0 + 14, 74, 0.4);
    top += 16;
  }
  // Bar: top = full scale, bottom = 0 (linear) or lo (log).
  const int bx = x0 + 16, bottom = l.height - legend;
  drawScaleBar(out, bx, top, bottom, s, colormap);
  std::vector<cv::Vec3b> colours;
  for (const Rgb8& c : colormapTable(colormap)) colours.push_back(bgr(c));
  // Legend: every class with how many pixels it has.
  std::vector<cv::Vec3b> grey;
  for (int g = kQuantizationGrey[0]; g <= kQuantizationGrey[1]; ++g) grey.emplace_back(g, g, g);
  const std::vector<cv::Vec3b> swatches[kRows] = {
      {bgr(kMismatchColour)},  {bgr(kVisibilityColour)}, colours, grey, {bgr(kNonFiniteColour)},
      {bgr(kUncoveredColour)}, {bgr(kAntiAliasedColour)}};
  const char* name[kRows] = {"coverage", "visibility", "shading",     "quantization",
                             "NaN/Inf",  "uncovered",  "anti-aliased"};
  for (int i = 0; i < rows; ++i) {
    const int y = bottom + 26 + kRowHeight * i;
    swatch(out, bx, y - 11, swatches[i]);
    const std::string count =
        i == kRowVisibility && !ids ? std::string("n/a (no ids)") : std::to_string(counts[i]);
    text(out, std::string(name[i]) + " " + count, bx + 22, y, 0.4);
  }
  const int y = bottom + 26 + kRowHeight * rows;
  cv::circle(out, cv::Point(bx + 7, y - 4), 6, kRingColour, 2, cv::LINE_AA);
  text(out, marks > 0 ? std::string("worst, in both") : std::string("no error in both"), bx + 22, y,
       0.4);
}

}  // namespace

HeatmapLayout heatmapLayout(const PictureRegion& region) {
  HeatmapLayout l;
  l.region = region;
  l.zoom = region.zoom;
  l.mapWidth = region.width * l.zoom;
  l.mapHeight = region.height * l.zoom;
  l.panelWidth = kHeatmapPanelWidth;
  l.width = l.mapWidth + l.panelWidth;
  l.height = std::max(l.mapHeight, kHeatmapMinHeight);
  return l;
}

HeatmapLayout heatmapLayout(int width, int height) {
  return heatmapLayout(PictureRegion{0, 0, width, height, autoZoom(width, height)});
}

HeatmapLayout heatmapLayout(int width, int height, const HeatmapOptions& options) {
  return heatmapLayout(pictureRegion(width, height, options.crop, options.zoom));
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

namespace {

cv::Mat heatmapPicture(const ErrorMap& map, const HeatmapOptions& options) {
  if (map.width < 0 || map.height < 0 ||
      map.error.size() != static_cast<std::size_t>(map.width) * map.height)
    throw std::invalid_argument("renderHeatmap: error size does not match width x height");
  const HeatmapLayout l = heatmapLayout(map.width, map.height, options);
  const PictureRegion& r = l.region;
  // Rows in bands on every core; each band counts its own rows, summed afterwards.
  constexpr int kBandRows = 64;
  const Scale s = makeScale(map, options, kBandRows);
  const ScaleIndex index(s);
  const auto& colours = colormapTable(options.colormap);
  // Not filled: the map is drawn over and the panel fills itself (drawPanel); only what lies
  // below a short map is filled here. At zoom 1 the map is coloured straight into the picture
  // (no second image to enlarge and copy: 100 MB less fresh memory at 4096x4096).
  cv::Mat out(l.height, l.width, CV_8UC3);
  // Its pages in 2 MiB, faulted in by all cores, as for the images (HugePages.hpp).
  adviseHugePages(out.data, out.total() * out.elemSize());
  populateInParallel(out.data, out.total() * out.elemSize());
  if (l.height > l.mapHeight)
    out(cv::Rect(0, l.mapHeight, l.mapWidth, l.height - l.mapHeight)).setTo(kPanelColour);
  cv::Mat small = r.zoom == 1 ? out(cv::Rect(0, 0, l.mapWidth, l.mapHeight))
                              : cv::Mat(r.height, r.width, CV_8UC3);
  const int bands = (map.height + kBandRows - 1) / kBandRows;
  std::vector<std::array<long, kRows>> bandCounts(static_cast<std::size_t>(bands));
  core::forEachBand(bands, [&](int band) {
    std::array<long, kRows>& counts = bandCounts[static_cast<std::size_t>(band)];
    counts.fill(0);
    const int y1 = std::min(map.height, (band + 1) * kBandRows);
    for (int y = band * kBandRows; y < y1; ++y) {
      const bool inRows = y >= r.y && y < r.y + r.height;
      cv::Vec3b* row = inRows ? small.ptr<cv::Vec3b>(y - r.y) : nullptr;
      for (int x = 0; x < map.width; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * map.width + x;
        const std::uint8_t f = flagsAt(map, i);
        const bool a = f & ErrorMap::kCoveredA, b = f & ErrorMap::kCoveredB;
        const float e = map.error[i];
        cv::Vec3b c;
        if (f & ErrorMap::kNonFinite) {
          c = bgr(kNonFiniteColour);
          ++counts[kRowNonFinite];
        } else if (f & ErrorMap::kAntiAliased) {
          c = bgr(kAntiAliasedColour);
          ++counts[kRowAntiAliased];
        } else if (a != b) {
          c = bgr(kMismatchColour);
          ++counts[kRowCoverage];
        } else if (f & ErrorMap::kVisibility) {
          c = bgr(kVisibilityColour);
          ++counts[kRowVisibility];
        } else if (f & ErrorMap::kQuantization) {
          const unsigned char g = quantizationGrey(e);
          c = cv::Vec3b(g, g, g);
          ++counts[kRowQuantization];
        } else if (!a && e == 0.0f) {
          // Background in both that agrees: dark, so the object stands out.
          c = bgr(kUncoveredColour);
          ++counts[kRowUncovered];
        } else {
          c = bgr(colours[static_cast<std::size_t>(index(e))]);
          if (a && e > 0.0f) ++counts[kRowShading];
        }
        if (row && x >= r.x && x < r.x + r.width) row[x - r.x] = c;
      }
    }
  });
  long counts[kRows] = {};
  for (const auto& band : bandCounts)
    for (int k = 0; k < kRows; ++k) counts[k] += band[static_cast<std::size_t>(k)];
  const std::vector<MarkedPixel> marks = worstPixels(map, options.marks);
  if (r.width > 0 && r.height > 0) {
    cv::Mat picture = out(cv::Rect(0, 0, l.mapWidth, l.mapHeight));
    if (r.zoom != 1) enlarge(small, r.zoom).copyTo(picture);
    drawMarks(picture, r, marks);
  }
  const bool cropped = r.x != 0 || r.y != 0 || r.width != map.width || r.height != map.height;
  drawPanel(out, l, s, options.colormap, map.maxError(), map.ids, map.antiAliasing, counts,
            static_cast<int>(marks.size()), cropped);
  return out;
}

}  // namespace

core::Image renderHeatmap(const ErrorMap& map, const HeatmapOptions& options) {
  return fromBgr8(heatmapPicture(map, options));
}

void writeHeatmap(const std::string& path, const ErrorMap& map, const HeatmapOptions& options) {
  writeBgr8Png(path, heatmapPicture(map, options));
}

}  // namespace phongdiff::compare
