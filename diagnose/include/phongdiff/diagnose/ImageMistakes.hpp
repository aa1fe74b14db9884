#pragma once
// The mistakes that happen to the image after shading (docs/diagnose.md), applied to a
// float render in place. The geometric ones move coverage (alpha) and triangle ids with
// the pixels; the value ones touch R, G, B only.
#include "phongdiff/core/Image.hpp"

namespace phongdiff::diagnose {

void mirrorX(core::Image& image);  // column x -> width - 1 - x
void flipY(core::Image& image);    // row y -> height - 1 - y
void swapRb(core::Image& image);   // R <-> B

// What an 8-bit writer does with an unclamped value v: saturate: clamp(v, 0, 1) (the
// model's writer); wrap: q = round(v * 255) taken mod 256 (a cast to uint8 of an int),
// negative values 0, then q / 255.
void saturate(core::Image& image);
void wrapEightBit(core::Image& image);

// The sRGB transfer function on clamp(v, 0, 1): 12.92 v up to 0.0031308, else
// 1.055 v^(1/2.4) - 0.055 (IEC 61966-2-1).
void gammaEncode(core::Image& image);

}  // namespace phongdiff::diagnose
