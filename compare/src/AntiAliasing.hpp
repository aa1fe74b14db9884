#pragma once
// The anti-aliasing test (phongdiff/compare/AntiAliasing.hpp) over any RGBA pixel source:
// Pixels has width, height and void load(int x, int y, float out[4]).
#include <cstring>

namespace phongdiff::compare {

namespace aa {

inline bool same(const float* p, const float* q) {
  return p[0] == q[0] && p[1] == q[1] && p[2] == q[2] && p[3] == q[3];
}

// Luma of centre minus neighbour, over white where either is not opaque; where the luma is
// the same but alpha is not, half the alpha difference (pixelmatch's rule).
inline double lumaDelta(const float* c, const float* n) {
  double dr = double(c[0]) - n[0], dg = double(c[1]) - n[1], db = double(c[2]) - n[2];
  const double da = double(c[3]) - n[3];
  if (dr == 0 && dg == 0 && db == 0 && da == 0) return 0.0;
  if (c[3] < 1.0f || n[3] < 1.0f) {
    dr = double(c[0]) * c[3] - double(n[0]) * n[3] - da;
    dg = double(c[1]) * c[3] - double(n[1]) * n[3] - da;
    db = double(c[2]) * c[3] - double(n[2]) * n[3] - da;
    const double d = dr * 0.29889531 + dg * 0.58662247 + db * 0.11448223;
    return d == 0.0 && da != 0.0 ? da / 2 : d;
  }
  return dr * 0.29889531 + dg * 0.58662247 + db * 0.11448223;
}

// 3 or more of the 8 neighbours have the pixel's value (the image's edge counts as one).
template <typename Pixels>
bool hasManySiblings(const Pixels& img, int x1, int y1) {
  const int x0 = x1 > 0 ? x1 - 1 : 0, y0 = y1 > 0 ? y1 - 1 : 0;
  const int x2 = x1 < img.width - 1 ? x1 + 1 : img.width - 1;
  const int y2 = y1 < img.height - 1 ? y1 + 1 : img.height - 1;
  int zeroes = x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2 ? 1 : 0;
  float centre[4], n[4];
  img.load(x1, y1, centre);
  for (int x = x0; x <= x2; ++x)
    for (int y = y0; y <= y2; ++y) {
      if (x == x1 && y == y1) continue;
      img.load(x, y, n);
      zeroes += same(centre, n) ? 1 : 0;
      if (zeroes > 2) return true;
    }
  return false;
}

// Neighbours in pixelmatch's order (columns, then rows in a column): the first of equal
// darkest or brightest deltas is the one kept.
template <typename Pixels>
bool antiAliased(const Pixels& img, const Pixels& other, int x1, int y1) {
  const int x0 = x1 > 0 ? x1 - 1 : 0, y0 = y1 > 0 ? y1 - 1 : 0;
  const int x2 = x1 < img.width - 1 ? x1 + 1 : img.width - 1;
  const int y2 = y1 < img.height - 1 ? y1 + 1 : img.height - 1;
  int zeroes = x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2 ? 1 : 0;
  double min = 0, max = 0;
  int minX = 0, minY = 0, maxX = 0, maxY = 0;
  float centre[4], n[4];
  img.load(x1, y1, centre);
  for (int x = x0; x <= x2; ++x)
    for (int y = y0; y <= y2; ++y) {
      if (x == x1 && y == y1) continue;
      img.load(x, y, n);
      const double delta = lumaDelta(centre, n);
      if (delta == 0) {
        if (++zeroes > 2) return false;  // part of a flat region
      } else if (delta < min) {
        min = delta;
        minX = x;
        minY = y;
      } else if (delta > max) {
        max = delta;
        maxX = x;
        maxY = y;
      }
    }
  if (min == 0 || max == 0) return false;  // not between a darker and a brighter pixel
  return (hasManySiblings(img, minX, minY) && hasManySiblings(other, minX, minY)) ||
         (hasManySiblings(img, maxX, maxY) && hasManySiblings(other, maxX, maxY));
}

}  // namespace aa

struct FloatPixels {
  const float* rgba;
  int width, height;
  void load(int x, int y, float* out) const {
    std::memcpy(out, rgba + (static_cast<std::size_t>(y) * width + x) * 4, 4 * sizeof(float));
  }
};

struct BytePixels {
  const unsigned char* rgba;
  int width, height;
  const float* value;  // float(v / 255.0) of every byte
  void load(int x, int y, float* out) const {
    const unsigned char* p = rgba + (static_cast<std::size_t>(y) * width + x) * 4;
    for (int c = 0; c < 4; ++c) out[c] = value[p[c]];
  }
};

// A pixel over the threshold is left out when it is anti-aliased in A or in B (pixelmatch's
// and odiff's rule).
template <typename Pixels>
bool antiAliasedInEither(const Pixels& a, const Pixels& b, int x, int y) {
  return aa::antiAliased(a, b, x, y) || aa::antiAliased(b, a, x, y);
}

}  // namespace phongdiff::compare
