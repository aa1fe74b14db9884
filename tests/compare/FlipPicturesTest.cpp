// The ꟻLIP map as a picture and as values (FlipPictures.hpp), and ꟻLIP inside compare().
#include "phongdiff/compare/FlipPictures.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "TestImages.hpp"
#include "phongdiff/compare/Colormap.hpp"
#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::compare {
namespace {

using test::filled;

FlipResult gradientPair() {
  core::Image a = filled(40, 20, 0, 0, 0), b = filled(40, 20, 0, 0, 0);
  for (int x = 0; x < 40; ++x)
    for (int y = 0; y < 20; ++y) b.pixel(x, y)[0] = b.pixel(x, y)[1] = b.pixel(x, y)[2] = x / 39.0f;
  return flip({a, PixelEncoding::Linear, ""}, {b, PixelEncoding::Linear, ""});
}

TEST(FlipPictures, ValuesRoundTripThroughTheExr) {
  const FlipResult r = gradientPair();
  phongdiff::test::TempDir dir;
  writeFlipValues(dir.file("flip.exr"), r.map);
  const core::Image back = readImage(dir.file("flip.exr"));  // one channel Y: read as grey
  ASSERT_EQ(back.width, 40);
  ASSERT_EQ(back.height, 20);
  for (std::size_t i = 0; i < r.map.values.size(); ++i) {
    ASSERT_EQ(back.rgba[4 * i], r.map.values[i]);
    ASSERT_EQ(back.rgba[4 * i + 2], r.map.values[i]);
  }
}

// Laid out as the heatmap (map at its zoom on the left, the legend panel on the right); each
// pixel is magma at round(255 v), as the reference colours its maps.
TEST(FlipPictures, MapIsMagmaBesideAScaleBar) {
  const FlipResult r = gradientPair();
  const core::Image picture = renderFlipMap(r.map, r.figures);
  const HeatmapLayout l = heatmapLayout(40, 20);
  ASSERT_EQ(picture.width, l.width);
  ASSERT_EQ(picture.height, l.height);
  for (int x = 0; x < 40; ++x) {
    const float v = r.map.values[static_cast<std::size_t>(5 * 40 + x)];
    const Rgb8 c = colormapColour(Colormap::Magma, v);
    const float* p = picture.pixel(x * l.zoom + l.zoom / 2, 5 * l.zoom + l.zoom / 2);
    EXPECT_EQ(std::lround(p[0] * 255), c.r) << x;
    EXPECT_EQ(std::lround(p[1] * 255), c.g) << x;
    EXPECT_EQ(std::lround(p[2] * 255), c.b) << x;
  }
  // The bar's top is magma's last colour, its bottom the first.
  const auto& table = colormapTable(Colormap::Magma);
  const float* top = picture.pixel(l.mapWidth + 27, 77);
  EXPECT_EQ(std::lround(top[0] * 255), table[255].r);
  const float* bottom = picture.pixel(l.mapWidth + 27, l.height - 24);
  EXPECT_EQ(std::lround(bottom[2] * 255), table[0].b);
}

// compare() with a request: the map beside the error map, the figures in the JSON, the
// reference as asked (B here: the GL image of check).
TEST(FlipPictures, CompareCarriesTheFlipFigures) {
  core::Image a = filled(30, 30, 0.2f, 0.3f, 0.4f), b = a;
  b.pixel(10, 10)[0] = 0.9f;
  CompareOptions o;
  o.flip = FlipRequest{};
  o.flip->reference = FlipReference::B;
  const Comparison c = compare(a, b, o);
  ASSERT_TRUE(c.flip && c.metrics.flip);
  const FlipResult direct = flip({b, PixelEncoding::Linear, ""}, {a, PixelEncoding::Linear, ""});
  EXPECT_EQ(c.flip->values, direct.map.values);
  const nlohmann::json j = c.toJson();
  EXPECT_EQ(j["flip"]["mode"], "hdr");
  EXPECT_EQ(j["flip"]["histogram"].size(), 100u);
  EXPECT_EQ(j["flip"]["exposures"]["count"], 2);
  for (const char* key :
       {"ppd", "mean", "weighted_median", "weighted_q1", "weighted_q3", "min", "max"})
    EXPECT_TRUE(j["flip"][key].is_number()) << key;
  EXPECT_FALSE(compare(a, b).toJson().contains("flip"));
}

}  // namespace
}  // namespace phongdiff::compare
