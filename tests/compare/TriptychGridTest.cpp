// check --terms-grid's figure: triptychs placed in rows, kept in 8 bits.
#include <gtest/gtest.h>

#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/compare/Triptych.hpp"
#include "phongdiff/compare/TriptychGrid.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::compare {
namespace {

core::Image gradient(int w, int h, float shift) {
  core::Image im(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = im.pixel(x, y);
      p[0] = static_cast<float>(x) / w;
      p[1] = static_cast<float>(y) / h;
      p[2] = shift;
      p[3] = 1.0f;
    }
  return im;
}

TEST(TriptychGrid, CellsSitInRowsWithGapsOfFillAndKeepTheirPixels) {
  // Row 0: two triptychs of 40 x 30 images; row 1: one of 60 x 20 images. Gap 8, fill red.
  const core::Image a = gradient(40, 30, 0.2f), b = gradient(40, 30, 0.3f);
  const core::Image c = gradient(60, 20, 0.5f), d = gradient(60, 20, 0.7f);
  const Comparison ab = compare(a, b), cd = compare(c, d);
  const std::array<std::string, 3> labels{"A", "B", "|A - B|"};
  TriptychGrid grid(8, {255, 0, 0});
  grid.add(0, a, b, ab.errors, labels, {});
  grid.add(0, b, a, compare(b, a).errors, labels, {});
  grid.add(1, c, d, cd.errors, labels, {});
  const test::TempDir dir;
  const std::string path = dir.file("grid.png");
  grid.writePng(path);
  const core::Image g = readImage(path);
  const core::Image t0 = renderTriptych(a, b, ab.errors, labels, {});
  const core::Image t1 = renderTriptych(c, d, cd.errors, labels, {});
  // As wide as the widest row, the rows' heights plus one gap.
  EXPECT_EQ(g.width, std::max(2 * t0.width + 8, t1.width));
  EXPECT_EQ(g.height, std::max(t0.height, t0.height) + 8 + t1.height);
  // The first cell's pixels as renderTriptych draws them (8 bits either way).
  for (const auto& [x, y] : {std::pair{0, 0}, {t0.width / 2, t0.height / 2}, {t0.width - 1, 5}})
    for (int k = 0; k < 3; ++k) EXPECT_EQ(g.pixel(x, y)[k], t0.pixel(x, y)[k]) << x << "," << y;
  // The second row's cell below the gap, and the gap itself in the fill colour.
  EXPECT_EQ(g.pixel(3, t0.height + 8 + 3)[1], t1.pixel(3, 3)[1]);
  const float* gap = g.pixel(t0.width + 3, 10);
  EXPECT_EQ(gap[0], 1.0f);
  EXPECT_EQ(gap[1], 0.0f);
  EXPECT_EQ(gap[2], 0.0f);
  // The memory estimate covers the cells, the picture and the encoder's copy.
  EXPECT_EQ(triptychGridNeed(40, 30, {}, 2),
            static_cast<std::uint64_t>(t0.width) * t0.height * 9 * 2);
}

}  // namespace
}  // namespace phongdiff::compare
