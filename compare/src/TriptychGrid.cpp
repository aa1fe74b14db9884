#include "phongdiff/compare/TriptychGrid.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "CvImage.hpp"
#include "TriptychPicture.hpp"

namespace phongdiff::compare {

TriptychGrid::TriptychGrid(int gap, const std::array<unsigned char, 3>& fillRgb)
    : gap_(gap), fillRgb_(fillRgb) {}

void TriptychGrid::add(std::size_t row, const core::Image& a, const core::Image& b,
                       const ErrorMap& map, const std::array<std::string, 3>& labels,
                       const HeatmapOptions& options) {
  if (row > rows_.size()) throw std::logic_error("TriptychGrid::add: rows are added in order");
  const cv::Mat picture = triptychPicture(a, b, map, labels, options);
  Cell cell;
  cell.width = picture.cols;
  cell.height = picture.rows;
  cell.bgr.resize(static_cast<std::size_t>(picture.cols) * picture.rows * 3);
  for (int y = 0; y < picture.rows; ++y)
    std::memcpy(cell.bgr.data() + static_cast<std::size_t>(y) * picture.cols * 3, picture.ptr(y),
                static_cast<std::size_t>(picture.cols) * 3);
  if (row == rows_.size()) rows_.emplace_back();
  rows_[row].push_back(std::move(cell));
}

void TriptychGrid::writePng(const std::string& path) const {
  int width = 0, height = 0;
  std::vector<int> rowHeights;
  for (const auto& row : rows_) {
    int w = 0, h = 0;
    for (const Cell& c : row) {
      w += (w > 0 ? gap_ : 0) + c.width;
      h = std::max(h, c.height);
    }
    width = std::max(width, w);
    height += (height > 0 ? gap_ : 0) + h;
    rowHeights.push_back(h);
  }
  cv::Mat grid(std::max(height, 1), std::max(width, 1), CV_8UC3,
               cv::Scalar(fillRgb_[2], fillRgb_[1], fillRgb_[0]));
  int top = 0;
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    int left = 0;
    for (const Cell& c : rows_[r]) {
      for (int y = 0; y < c.height; ++y)
        std::memcpy(grid.ptr(top + y) + static_cast<std::size_t>(left) * 3,
                    c.bgr.data() + static_cast<std::size_t>(y) * c.width * 3,
                    static_cast<std::size_t>(c.width) * 3);
      left += c.width + gap_;
    }
    top += rowHeights[r] + gap_;
  }
  writeBgr8Png(path, grid);
}

std::uint64_t triptychGridNeed(int width, int height, const HeatmapOptions& options, int cells) {
  const cv::Size cell = triptychSize(width, height, options);
  // 3 bytes a pixel, three times: the cells, the picture, the encoder's copy of its rows.
  return static_cast<std::uint64_t>(cell.width) * static_cast<std::uint64_t>(cell.height) * 9 *
         static_cast<std::uint64_t>(cells);
}

}  // namespace phongdiff::compare
