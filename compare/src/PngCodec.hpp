#pragma once
// PNG through libpng itself, with its error handler turned into our InputError and its
// warnings silenced, so that the user sees only phongdiff's one line; the header is read
// first so that the memory decoding needs is within the budget before it is allocated.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

// `bytes` is the whole file. Every colour type and bit depth: grey becomes R = G = B,
// a palette its colours, tRNS an alpha channel; values are divided by 255 or 65535 (no
// gamma applied); alpha is 1 when the file has none. Throws core::InputError.
// The common 8-bit files go through decodePngFast (PngFastDecoder.hpp), the rest through
// decodePngWithLibpng: the same pixels, or the same error, either way.
core::Image decodePng(std::string_view bytes, const std::string& path);
core::Image decodePngWithLibpng(std::string_view bytes, const std::string& path);

// The memory budget of decoding a width x height PNG of that bit depth (8 or 16), checked
// before anything is allocated. Throws core::InputError.
void requirePngDecodeMemory(std::uint64_t width, std::uint64_t height, int bitDepth,
                            const std::string& path);

// An 8-bit RGB PNG of `height` rows of `width` BGR pixels, row y at bgr + y * stride, with
// the settings of OpenCV's encoder (filter Sub, zlib level 1, the RLE strategy): the same
// bytes as cv::imencode(".png") gave, without linking OpenCV's codecs, whose dependencies
// (GDAL and some 120 more libraries) took a quarter of a second to load at every start.
// Throws std::runtime_error("PATH: cannot encode PNG (libpng: ...)").
std::vector<unsigned char> encodeBgr8Png(const unsigned char* bgr, int width, int height,
                                         std::size_t stride, const std::string& path);

}  // namespace phongdiff::compare
