#pragma once
// What an image's values mean, which ꟻLIP must know and core::Image does not say: values
// read from a PNG are sRGB-encoded (8 or 16 bits per sample, divided by 255 or 65535 by
// readImage), values read from an EXR or made by a renderer are linear. The caller states it
// (docs/flip.md, "Which values are sRGB"): for a file, pixelEncodingOf(path); for a render,
// PixelEncoding::Linear.
#include <string>

namespace phongdiff::compare {

enum class PixelEncoding {
  Srgb8,   // sRGB-encoded samples of at most 8 bits (PNG of bit depth 1 to 8)
  Srgb16,  // sRGB-encoded 16-bit samples (PNG of bit depth 16)
  Linear,  // linear values (EXR, renders)
};

// From the file's signature and, for a PNG, the bit depth in its header (the same test
// readImage makes, so a misnamed file is judged by its bytes). Throws core::InputError
// ("PATH: ...") when the file cannot be read or is neither a PNG nor an EXR.
PixelEncoding pixelEncodingOf(const std::string& path);

const char* pixelEncodingName(PixelEncoding encoding);  // "sRGB 8-bit", "sRGB 16-bit", "linear"

}  // namespace phongdiff::compare
