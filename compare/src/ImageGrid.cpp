#include "phongdiff/compare/ImageGrid.hpp"

#include <algorithm>
#include <cstring>

namespace phongdiff::compare {

core::Image gridOf(const std::vector<std::vector<core::Image>>& rows, int gap,
                   const float fill[3]) {
  int width = 0, height = 0;
  std::vector<int> rowHeights;
  for (const auto& row : rows) {
    int w = 0, h = 0;
    for (const core::Image& im : row) {
      w += (w > 0 ? gap : 0) + im.width;
      h = std::max(h, im.height);
    }
    width = std::max(width, w);
    height += (height > 0 ? gap : 0) + h;
    rowHeights.push_back(h);
  }
  core::Image grid(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      float* p = grid.pixel(x, y);
      p[0] = fill[0];
      p[1] = fill[1];
      p[2] = fill[2];
      p[3] = 1.0f;
    }
  int top = 0;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    int left = 0;
    for (const core::Image& im : rows[r]) {
      for (int y = 0; y < im.height; ++y)
        std::memcpy(grid.pixel(left, top + y), im.pixel(0, y),
                    sizeof(float) * 4 * static_cast<std::size_t>(im.width));
      left += im.width + gap;
    }
    top += rowHeights[r] + gap;
  }
  return grid;
}

}  // namespace phongdiff::compare
