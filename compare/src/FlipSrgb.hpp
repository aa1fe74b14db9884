#pragma once
// sRGB-encoded samples to linear values as the reference tool decodes a PNG: the 8-bit
// sample k (16-bit samples keep their high byte, as stb_image reduces them) becomes k / 255
// in float, then the sRGB curve (c / 12.92 up to 0.04045, else ((c + 0.055) / 1.055)^2.4).
// The sample is recovered from readImage's value (k / 255 or k / 65535).
#include <algorithm>

namespace phongdiff::compare {

// The 256 linear values of the 8-bit samples.
const float* srgbTable();

// The integer sample of readImage's value k / 255 (or k / 65535): k, clamped to the range
// (NaN gives 0).
inline int srgbSample8(float value) {
  const float k = value * 255.0f + 0.5f;
  return k > 0.0f ? static_cast<int>(std::min(k, 255.0f)) : 0;
}
inline int srgbSample16(float value) {
  const float k = value * 65535.0f + 0.5f;
  return k > 0.0f ? static_cast<int>(std::min(k, 65535.0f)) : 0;
}

inline float srgb8ToLinear(float value) {
  return srgbTable()[srgbSample8(value)];
}
inline float srgb16ToLinear(float value) {
  return srgbTable()[srgbSample16(value) >> 8];
}

}  // namespace phongdiff::compare
