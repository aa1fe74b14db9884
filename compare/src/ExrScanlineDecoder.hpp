#pragma once
// Scan-line EXR files without compression or with ZIPS / ZIP (what phongdiff and most tools
// write), decoded by us rather than by OpenEXR 3.1: libdeflate's inflate is several times
// zlib's, the chunks are decoded on all cores straight into the image (no intermediate
// frame buffer), and every chunk is checked against the offset table and its expected size.
// Other files (tiled, other compressions) stay with OpenEXR (ExrCodec.cpp).
#include <string>
#include <string_view>

#include "ExrHeader.hpp"
#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

// Whether decodeExrScanlines reads this (already parsed and checked) header's file.
bool decodesExrScanlines(const ExrHeader& header);

// Fills image.rgba (width x height x 4, sized by the caller) from the channels R, G, B, A
// or Y, A (grey: Y into R, G and B; a missing A is 1) and, when image.primitive is sized,
// image.primitive from kTriangleIdChannel (file value id + 1, 0 for none). The channels are
// those ExrCodec checked. Throws core::InputError(path, "byte N" or "chunk N", what).
void decodeExrScanlines(std::string_view bytes, const ExrHeader& header, core::Image& image,
                        const std::string& path);

}  // namespace phongdiff::compare
