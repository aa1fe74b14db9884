#pragma once
// An 8-bit RGBA image as a PNG holds it: a quarter of the float image's memory, for comparing
// screenshots (docs/compare-speed.md). compare() of two ByteImages gives, bit for bit, the
// figures and the error map compare() gives on toImage() of them.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

struct ByteImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // 4 bytes per pixel, row 0 at the top; alpha 255 if absent
};

// The float image readImage gives for the same file: each byte v as float(v / 255.0).
core::Image toImage(const ByteImage& image);

// The PNG at `path` as bytes, when it is one of the common 8-bit files (grey, grey + alpha, RGB
// or RGBA, not interlaced, no palette or tRNS, well-formed); nothing otherwise (readImage
// reads those), nor for an EXR. Throws core::InputError as readImage does for a file that
// cannot be read or does not fit the memory budget.
std::optional<ByteImage> readByteImage(const std::string& path);

}  // namespace phongdiff::compare
