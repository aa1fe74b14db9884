#include "phongdiff/compare/FlipOptions.hpp"

#include "FlipConstants.hpp"

namespace phongdiff::compare {

float pixelsPerDegree(float distanceMetres, float displayWidthMetres, float displayWidthPixels) {
  return distanceMetres * (displayWidthPixels / displayWidthMetres) * (flipconst::kPi / 180.0f);
}

float defaultPixelsPerDegree() {
  return pixelsPerDegree(0.7f, 0.7f, 3840.0f);
}

const char* flipModeName(FlipMode mode) {
  return mode == FlipMode::Hdr ? "hdr" : "ldr";
}

const char* toneMapperName(ToneMapper mapper) {
  switch (mapper) {
    case ToneMapper::Aces:
      break;
    case ToneMapper::Hable:
      return "hable";
    case ToneMapper::Reinhard:
      return "reinhard";
  }
  return "aces";
}

}  // namespace phongdiff::compare
