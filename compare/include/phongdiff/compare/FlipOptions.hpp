#pragma once
// The settings of a ꟻLIP evaluation (docs/flip.md): mode, pixels per degree, tone mapper.
#include <optional>

namespace phongdiff::compare {

// LDR-FLIP (Andersson et al., HPG 2020) compares two images in [0, 1]; HDR-FLIP (Andersson
// et al., EGSR 2021) compares linear images of any range as the maximum of LDR-FLIP over
// tone-mapped exposures of both.
enum class FlipMode { Ldr, Hdr };

// The tone mappers of HDR-FLIP: ACES (Narkowicz's fit, with 0.6 as pre-exposure), Hable
// (Uncharted 2) and Reinhard (on luminance).
enum class ToneMapper { Aces, Hable, Reinhard };

// Pixels per degree of visual angle of an observer DISTANCE metres from a display WIDTH
// metres wide showing PIXELS columns: distance * (pixels / width) * pi / 180, in float as
// the reference computes it.
float pixelsPerDegree(float distanceMetres, float displayWidthMetres, float displayWidthPixels);

// The reference's default observer: 0.7 m from a 0.7 m wide 3840-pixel display, 67.02 ppd.
float defaultPixelsPerDegree();

// The accepted range of pixels per degree. Below kMinPixelsPerDegree the edge and point
// filters (a Gaussian of sigma 0.041 ppd pixels) have no weight off their centre and their
// normalisation divides by zero (the reference then writes NaN everywhere); above
// kMaxPixelsPerDegree the colour filters would span more than 270 pixels.
inline constexpr float kMinPixelsPerDegree = 1.75f;
inline constexpr float kMaxPixelsPerDegree = 1000.0f;

struct FlipOptions {
  // Empty: LDR-FLIP when both images are sRGB-encoded (PNG), HDR-FLIP when either is linear.
  // Ldr on linear images clamps them to [0, 1]; Hdr on sRGB images decodes them to linear.
  std::optional<FlipMode> mode;
  float ppd = defaultPixelsPerDegree();
  ToneMapper toneMapper = ToneMapper::Aces;  // HDR-FLIP only
  int threads = 0;                           // 0: one per hardware thread; no value depends on it
};

const char* flipModeName(FlipMode mode);        // "ldr", "hdr"
const char* toneMapperName(ToneMapper mapper);  // "aces", "hable", "reinhard"

}  // namespace phongdiff::compare
