#include "FlipExposureRange.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "FlipConstants.hpp"
#include "FlipSrgb.hpp"

namespace phongdiff::compare {

namespace {

float linearValue(const FlipSource& s, float v) {
  switch (s.encoding) {
    case PixelEncoding::Srgb8:
      return srgb8ToLinear(v);
    case PixelEncoding::Srgb16:
      return srgb16ToLinear(v);
    case PixelEncoding::Linear:
      break;
  }
  return v;
}

// The larger root of a x^2 + b x + c = 0 (of b x + c = 0 when a is 0).
float largerRoot(float a, float b, float c) {
  if (a == 0.0f) return -c / b;
  const float d1 = -0.5f * (b / a);
  const float d2 = std::sqrt((d1 * d1) - (c / a));
  return d1 + d2;
}

}  // namespace

const float* toneCurve(ToneMapper mapper) {
  switch (mapper) {
    case ToneMapper::Reinhard:
      return flipconst::kToneCurves[0];
    case ToneMapper::Aces:
      break;
    case ToneMapper::Hable:
      return flipconst::kToneCurves[2];
  }
  return flipconst::kToneCurves[1];
}

FlipExposures flipExposures(const FlipSource& reference, ToneMapper mapper) {
  using namespace flipconst;
  const core::Image& image = *reference.image;
  const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
  std::vector<float> luminance(n);
  float largest = -1e30f;
  for (std::size_t i = 0; i < n; ++i) {
    const float* p = image.rgba.data() + 4 * i;
    const float r = linearValue(reference, p[0]), g = linearValue(reference, p[1]),
                b = linearValue(reference, p[2]);
    luminance[i] = kLuminance[0] * r + kLuminance[1] * g + kLuminance[2] * b;
    largest = std::max(luminance[i], largest);
  }
  const auto middle = luminance.begin() + static_cast<std::ptrdiff_t>(n / 2);
  std::nth_element(luminance.begin(), middle, luminance.end());
  const float median = *middle;

  // The exposure at which the tone curve reaches kExposureTarget for luminance 1.
  const float* t = toneCurve(mapper);
  const float x = largerRoot(t[0] - kExposureTarget * t[3], t[1] - kExposureTarget * t[4],
                             t[2] - kExposureTarget * t[5]);
  FlipExposures e;
  e.start = std::log2(x / largest);
  e.stop = std::log2(x / median);
  e.count = std::isfinite(e.start) && std::isfinite(e.stop)
                ? static_cast<int>(std::max(2.0f, std::ceil(e.stop - e.start)))
                : 0;
  return e;
}

}  // namespace phongdiff::compare
