#pragma once
// The colormaps of the heatmap (docs/pictures.md): 256-entry tables of 8-bit sRGB.
#include <array>
#include <optional>
#include <string>

namespace phongdiff::compare {

// magma (the default) and viridis: perceptually uniform, lightness rising with the
// error, readable in grey; turbo: more distinct hues, but its lightness is not monotonic.
enum class Colormap { Magma, Viridis, Turbo };

struct Rgb8 {
  unsigned char r = 0, g = 0, b = 0;
  bool operator==(const Rgb8&) const = default;
};

// Entry k is round(255 x the published float value), k = 0 (no error) .. 255 (full scale).
const std::array<Rgb8, 256>& colormapTable(Colormap map);

// The entry at level round(255 t), t clamped to [0, 1]; NaN gives the top entry (a
// NaN error is the worst one).
Rgb8 colormapColour(Colormap map, double t);

const char* colormapName(Colormap map);  // "magma", "viridis", "turbo"
std::optional<Colormap> colormapFromName(const std::string& name);

}  // namespace phongdiff::compare
