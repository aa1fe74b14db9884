#pragma once
// Reading colours back from the pictures in the picture tests.
#include <cmath>
#include <ostream>

#include "phongdiff/compare/Colormap.hpp"
#include "phongdiff/compare/Heatmap.hpp"
#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

// Found by argument-dependent lookup, so it stays in Rgb8's namespace.
inline void PrintTo(const Rgb8& c, std::ostream* os) {
  *os << "(" << int(c.r) << ", " << int(c.g) << ", " << int(c.b) << ")";
}

namespace test {

inline Rgb8 colourAt(const core::Image& picture, int x, int y) {
  const float* p = picture.pixel(x, y);
  const auto byte = [](float v) { return static_cast<unsigned char>(std::lround(v * 255.0f)); };
  return {byte(p[0]), byte(p[1]), byte(p[2])};
}

// The colour drawn for image pixel (x, y) (the centre of its zoom x zoom square).
inline Rgb8 mapColour(const core::Image& picture, const HeatmapLayout& l, int x, int y) {
  return colourAt(picture, (x - l.region.x) * l.zoom + l.zoom / 2,
                  (y - l.region.y) * l.zoom + l.zoom / 2);
}

inline Rgb8 rgb8(const unsigned char (&c)[3]) {
  return {c[0], c[1], c[2]};
}

// A ring pixel: white (the ring is white on a dark outline).
inline bool white(const Rgb8& c) {
  return c.r > 240 && c.g > 240 && c.b > 240;
}

}  // namespace test
}  // namespace phongdiff::compare
