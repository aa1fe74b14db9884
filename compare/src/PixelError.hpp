#pragma once
// The one definition of a pixel's error and coverage, shared by every figure and the error map.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "phongdiff/compare/ByteImage.hpp"
#include "phongdiff/core/Image.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/TextFormat.hpp"

namespace phongdiff::compare {

// |a - b| in double; a NaN/Inf on either side is the maximal error of [0, 1] images,
// so that no metric ever becomes NaN.
inline double channelError(float a, float b) {
  if (!std::isfinite(a) || !std::isfinite(b)) return 1.0;
  return std::fabs(static_cast<double>(a) - static_cast<double>(b));
}

// a - b with the sign kept; +1 where a is non-finite, -1 where only b is (the sign of
// channelError's 1 in the signed figures).
inline double channelSignedError(float a, float b) {
  if (!std::isfinite(a)) return 1.0;
  if (!std::isfinite(b)) return -1.0;
  return static_cast<double>(a) - static_cast<double>(b);
}

// max over R, G, B of channelError.
inline double pixelError(const float* a, const float* b) {
  double e = 0.0;
  for (int c = 0; c < 3; ++c) e = std::max(e, channelError(a[c], b[c]));
  return e;
}

// a - b of the channel with the largest channelError (the first on ties), its sign
// kept: + where a is brighter; +1 where a is non-finite, -1 where only b is.
inline double signedPixelError(const float* a, const float* b) {
  double e = 0.0, best = -1.0;
  for (int c = 0; c < 3; ++c) {
    const double abs = channelError(a[c], b[c]);
    if (abs > best) {
      best = abs;
      e = channelSignedError(a[c], b[c]);
    }
  }
  return e;
}

// A pixel is covered when alpha > 0.5 (NaN: not covered).
inline bool covered(const float* p) {
  return p[3] > 0.5f;
}

inline bool covered(const core::Image& image, int x, int y) {
  return covered(image.pixel(x, y));
}

inline bool pixelFinite(const float* p) {
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]) && std::isfinite(p[3]);
}

inline void requireSameSize(const core::Image& a, const core::Image& b) {
  for (const core::Image* image : {&a, &b})
    if (image->width < 0 || image->height < 0 ||
        image->rgba.size() != static_cast<std::size_t>(image->width) * image->height * 4)
      throw std::invalid_argument("image: rgba size does not match width x height x 4");
  for (const core::Image* image : {&a, &b})
    if (!image->primitive.empty() &&
        image->primitive.size() != static_cast<std::size_t>(image->width) * image->height)
      throw std::invalid_argument("image: primitive size is neither 0 nor width x height");
  if (a.width != b.width || a.height != b.height)
    throw core::InputError("image sizes differ: " + core::sizeText(a.width, a.height) + " vs " +
                           core::sizeText(b.width, b.height));
}

inline void requireSameSize(const ByteImage& a, const ByteImage& b) {
  for (const ByteImage* image : {&a, &b})
    if (image->width < 0 || image->height < 0 ||
        image->rgba.size() != static_cast<std::size_t>(image->width) * image->height * 4)
      throw std::invalid_argument("image: rgba size does not match width x height x 4");
  if (a.width != b.width || a.height != b.height)
    throw core::InputError("image sizes differ: " + core::sizeText(a.width, a.height) + " vs " +
                           core::sizeText(b.width, b.height));
}

}  // namespace phongdiff::compare
