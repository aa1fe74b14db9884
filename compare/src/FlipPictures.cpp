#include "phongdiff/compare/FlipPictures.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>

#include <algorithm>

#include "CvImage.hpp"
#include "ErrorScale.hpp"
#include "PictureDrawing.hpp"
#include "Printable.hpp"
#include "phongdiff/compare/ScaleBar.hpp"
#include "phongdiff/core/AtomicFile.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/ParallelBands.hpp"
#include "phongdiff/core/TextFormat.hpp"

namespace phongdiff::compare {

namespace {

// The region of the map in magma, one colour per pixel (not yet enlarged).
cv::Mat colouredRegion(const FlipMap& map, const PictureRegion& r) {
  cv::Mat small(r.height, r.width, CV_8UC3);
  constexpr int kBandRows = 64;
  core::forEachBand((r.height + kBandRows - 1) / kBandRows, [&](int band) {
    const int y1 = std::min(r.height, (band + 1) * kBandRows);
    for (int y = band * kBandRows; y < y1; ++y) {
      const float* v = map.values.data() + static_cast<std::size_t>(r.y + y) * map.width + r.x;
      cv::Vec3b* row = small.ptr<cv::Vec3b>(y);
      for (int x = 0; x < r.width; ++x) row[x] = bgr(colormapColour(Colormap::Magma, v[x]));
    }
  });
  return small;
}

void drawFlipPanel(cv::Mat& out, const HeatmapLayout& l, const FlipFigures& f, bool cropped) {
  const int x0 = l.mapWidth;
  legendText(out, "FLIP", x0 + 14, 22, 0.6);
  std::string mode = f.mode == FlipMode::Hdr ? std::string("HDR, ") + toneMapperName(f.toneMapper)
                                             : std::string("LDR");
  legendText(out, mode + core::formatText(", %.4g ppd", static_cast<double>(f.ppd)), x0 + 14, 42,
             0.4);
  legendText(out, "mean " + formatTick(f.mean) + ", max " + formatTick(f.max), x0 + 14, 58, 0.4);
  int top = 76;
  if (cropped) {
    legendText(out, cropCaption(l.region), x0 + 14, 74, 0.4);
    top += 16;
  }
  drawScaleBar(out, x0 + 16, top, l.height - 24, ErrorScale{}, Colormap::Magma);
}

cv::Mat flipPicture(const FlipMap& map, const FlipFigures& figures, const HeatmapOptions& options) {
  const HeatmapLayout l = heatmapLayout(map.width, map.height, options);
  const PictureRegion& r = l.region;
  cv::Mat out(l.height, l.width, CV_8UC3, kLegendPanelColour);
  if (r.width > 0 && r.height > 0) {
    const cv::Mat small = colouredRegion(map, r);
    cv::Mat picture = out(cv::Rect(0, 0, l.mapWidth, l.mapHeight));
    (r.zoom == 1 ? small : enlarge(small, r.zoom)).copyTo(picture);
  }
  const bool cropped = r.x != 0 || r.y != 0 || r.width != map.width || r.height != map.height;
  drawFlipPanel(out, l, figures, cropped);
  return out;
}

}  // namespace

core::Image renderFlipMap(const FlipMap& map, const FlipFigures& figures,
                          const HeatmapOptions& options) {
  return fromBgr8(flipPicture(map, figures, options));
}

void writeFlipMap(const std::string& path, const FlipMap& map, const FlipFigures& figures,
                  const HeatmapOptions& options) {
  writeBgr8Png(path, flipPicture(map, figures, options));
}

void writeFlipValues(const std::string& path, const FlipMap& map) {
  core::writeAtomic(path, [&](const std::string& temp) {
    try {
      Imf::Header header(map.width, map.height);
      header.compression() = Imf::ZIP_COMPRESSION;
      header.channels().insert("Y", Imf::Channel(Imf::FLOAT));
      Imf::FrameBuffer frame;
      frame.insert(
          "Y",
          Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(map.values.data())),
                     sizeof(float), sizeof(float) * static_cast<std::size_t>(map.width)));
      Imf::OutputFile file(temp.c_str(), header);
      file.setFrameBuffer(frame);
      file.writePixels(map.height);
    } catch (const std::exception& e) {
      throw core::InputError(path, "", "cannot write: " + printable(e.what(), 200));
    }
  });
}

}  // namespace phongdiff::compare
