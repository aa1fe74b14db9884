#pragma once
// EXR: scan-line NONE / ZIPS / ZIP files by our decoder (ExrScanlineDecoder.hpp), the others
// through OpenEXR itself, which reports every fault by exception (nothing on stderr). The
// header is checked by us first (ExrHeader.hpp) so that the memory it asks for is within
// the budget before either allocates it.
#include <string>
#include <string_view>

#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

// `bytes` is the whole file. Channels R, G, B (HALF or FLOAT) with an optional A are
// read as they are; Y with an optional A (luminance) is read as grey; a missing A is 1.
// An optional kTriangleIdChannel (UINT, id + 1) becomes Image::primitive. Other UINT
// channels, subsampled channels and any other channel set are refused naming the
// channels found. Throws core::InputError("path: place: what").
core::Image decodeExr(std::string_view bytes, const std::string& path);

// 32-bit float R, G, B, A (and kTriangleIdChannel when the image has ids),
// ZIP-compressed, into the file `path` (a temp file of writeAtomic). Throws
// core::InputError(messageName: "cannot write: ...").
void encodeExr(const core::Image& image, const std::string& path, const std::string& messageName);

}  // namespace phongdiff::compare
