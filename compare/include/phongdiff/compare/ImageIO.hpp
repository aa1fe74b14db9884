#pragma once
// Reading and writing renders (docs/metrics.md). EXR holds 32-bit float RGBA for
// comparison; PNG holds 8-bit RGB for people.
#include <string>

#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

// The EXR channel holding Image::primitive (docs/metrics.md, "Input"): UINT, one sample
// per pixel, triangle id + 1, 0 where no triangle is visible (primitive -1).
inline constexpr char kTriangleIdChannel[] = "phongdiff.triangle";

// EXR (OpenEXR: R, G, B [, A] in HALF or FLOAT as they are; Y [, A] as grey; alpha 1 if
// absent; kTriangleIdChannel, if present, into Image::primitive, else it stays empty;
// other UINT, subsampled or other channels refused) or PNG (libpng: any colour type,
// 8 or 16 bit, divided by 255 or 65535, palette and tRNS expanded, alpha 1 if absent).
// The format is taken from the file's signature, not its name. The decoded size is
// checked against core::MemoryBudget before decoding. Throws core::InputError("path:
// what") when the file is missing or unreadable (with strerror), not a PNG/EXR image,
// too big for the budget or damaged (with the library's reason); nothing is printed.
core::Image readImage(const std::string& path);

// By extension (case-insensitive): .exr writes 32-bit float RGBA and, when
// Image::primitive is not empty, kTriangleIdChannel; .png writes
// 8-bit RGB, round(clamp(v, 0, 1) * 255) with NaN -> 0. The bytes go to a temporary
// file in the same directory which is then renamed over `path`, so a reader never
// sees a half-written file and a failure leaves neither temp file nor output.
// Throws core::InputError on an unknown extension or an unwritable path, and
// std::invalid_argument on an empty or inconsistent image (rgba not width x height x 4,
// primitive neither empty nor width x height, or an id below -1).
void writeImage(const std::string& path, const core::Image& image);

}  // namespace phongdiff::compare
