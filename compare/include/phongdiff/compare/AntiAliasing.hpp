#pragma once
// Anti-aliased pixels as pixelmatch and odiff tell them (after V. Vysniauskas, "Anti-aliased
// pixel and intensity slope detector", 2009): among its 8 neighbours the pixel has a darker
// and a brighter one (by luma), fewer than 3 neighbours of its own value, and the darkest or
// the brightest neighbour has 3 or more neighbours of its own value in both images, so it lies
// on the slope between two flat regions. With CompareOptions::ignore_aa, a pixel over the
// threshold that is such a pixel in A or in B is left out of the over-threshold counts.
#include "phongdiff/compare/ByteImage.hpp"
#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

// Whether pixel (x, y) of `image` is anti-aliased, `other` the image it is compared with (the
// same size). Luma is Rec. 601's (0.29889531 R + 0.58662247 G + 0.11448223 B) of the values as
// they are, composited over white where alpha < 1 as pixelmatch does; a pixel's value is its
// four channels. Pixels outside the image count as equal neighbours, one for the edge.
bool isAntiAliased(const core::Image& image, const core::Image& other, int x, int y);
bool isAntiAliased(const ByteImage& image, const ByteImage& other, int x, int y);

}  // namespace phongdiff::compare
