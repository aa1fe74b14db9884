#pragma once
// Triptychs (Triptych.hpp) laid out in rows, for check --terms-grid's figure: each row its
// triptychs side by side, the rows one under the other, `gap` pixels of `fill` between
// them. Each is kept as the 8-bit pixels its PNG holds (3 bytes a pixel, where a
// core::Image takes 16), so eight 512 x 512 strips hold 20 MB, not 110.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "phongdiff/compare/ErrorMap.hpp"
#include "phongdiff/compare/Heatmap.hpp"
#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

class TriptychGrid {
 public:
  TriptychGrid(int gap, const std::array<unsigned char, 3>& fillRgb);

  // The triptych of a, b and map (renderTriptych's picture) at the end of row `row`; rows
  // are added in order (row <= the number of rows so far).
  void add(std::size_t row, const core::Image& a, const core::Image& b, const ErrorMap& map,
           const std::array<std::string, 3>& labels, const HeatmapOptions& options);

  // The grid as an 8-bit RGB PNG, atomically: as wide as the widest row, each row as tall
  // as its tallest triptych, the rest `fill`.
  void writePng(const std::string& path) const;

 private:
  struct Cell {
    int width = 0, height = 0;
    std::vector<unsigned char> bgr;  // rows of width BGR pixels
  };
  int gap_;
  std::array<unsigned char, 3> fillRgb_;
  std::vector<std::vector<Cell>> rows_;
};

// What a grid of `cells` triptychs of width x height images drawn with `options` holds
// while it is written (the cells, then the picture and the PNG encoder's rows besides
// them), for core::MemoryBudget.
std::uint64_t triptychGridNeed(int width, int height, const HeatmapOptions& options, int cells);

}  // namespace phongdiff::compare
