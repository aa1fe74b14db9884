#pragma once
// The PNGs of screenshots and renders decoded without libpng: 8-bit grey, grey + alpha, RGB
// or RGBA, not interlaced, no palette or tRNS. The IDAT stream is inflated whole by
// libdeflate (six times as fast as zlib through libpng on a 4096x4096 render) into the end of
// the image's own float buffer, and the rows unfiltered (PngUnfilter.hpp) and converted from
// there. Anything else, and any file that is not exactly
// well-formed (a CRC, a chunk out of place, a zlib window below 32 KiB, data after the
// stream, a filter type above 4), is left to libpng, so that every file gets libpng's
// pixels or libpng's error.
#include <optional>
#include <string>
#include <string_view>

#include "phongdiff/compare/ByteImage.hpp"
#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

// The image as decodePng would return it, or nothing when the file is outside the fast
// path. Throws core::InputError only for the memory budget, with decodePng's message.
std::optional<core::Image> decodePngFast(std::string_view bytes, const std::string& path);
// The same file as its bytes (toImage of it is decodePngFast's image).
std::optional<ByteImage> decodePngFastBytes(std::string_view bytes, const std::string& path);

}  // namespace phongdiff::compare
