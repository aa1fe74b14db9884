#pragma once
// Every differing pixel of two renders, sorted by its cause (docs/metrics.md,
// "Difference classes"), using the triangle-id buffers (scene::Image::primitive).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>

#include "phongdiff/scene/Image.hpp"

namespace phongdiff::compare {

// Half an 8-bit step: differences below it vanish when both images are written as PNG
// (unless they straddle a rounding boundary).
constexpr double kHalfStep = 0.5 / 255.0;

// In priority order: the first that applies wins. With e = max over R, G, B of the
// channel error (NaN/Inf -> 1) and "covered" = alpha > 0.5:
enum class PixelClass : std::uint8_t {
  kCoverage,      // covered in one image only (fill rule, snapping, clipping)
  kVisibility,    // covered in both, different triangle id (depth plane, ties); ids only
  kShading,       // covered in both, same triangle (or ids unknown), e >= kHalfStep
  kQuantization,  // covered in both, same triangle (or ids unknown), 0 < e < kHalfStep
  kBackground,    // covered in neither, e > 0 (the backgrounds differ)
  kEqual,         // e == 0 (and not coverage or visibility)
};
constexpr int kPixelClassCount = 6;

// Both images have one id per pixel (primitive.size() == width * height).
bool hasTriangleIds(const scene::Image& a, const scene::Image& b);

// `ids`: compare the triangle ids (pass hasTriangleIds(a, b)); without them a
// visibility difference lands in kShading or kQuantization.
PixelClass classifyPixel(const scene::Image& a, const scene::Image& b, int x, int y, bool ids);

// Error figures over one set of pixels (R, G, B pooled, in [0, 1]).
struct ClassFigures {
  long pixels = 0;
  double mse = 0.0;  // (1 / 3n) sum of squared channel errors; 0 for no pixels
  double rmse = 0.0;
  std::optional<double> psnr_db;  // 10 log10(1 / mse); nullopt when mse == 0
  double max_abs_error = 0.0;
  // First pixel (row-major) and channel with the largest error; -1 when it is 0.
  int max_abs_error_x = -1;
  int max_abs_error_y = -1;
  int max_abs_error_channel = -1;
  double mean_abs_error = 0.0;

  // {pixels, mse, rmse, psnr_db (or null), max_abs_error, max_abs_error_at ({x, y,
  // channel} or null), mean_abs_error}
  nlohmann::json toJson() const;
};

struct DifferenceClasses {
  bool ids = false;  // both images had triangle ids; false: visibility is empty and
                     // its differences are in shading/quantization; same_triangle empty
  ClassFigures coverage;
  ClassFigures visibility;
  ClassFigures shading;
  ClassFigures quantization;
  ClassFigures background;
  ClassFigures equal;
  // Covered in both with the same triangle id, equal pixels included: the shading
  // accuracy of the pixels both renderers drew from the same triangle.
  ClassFigures same_triangle;

  const ClassFigures& of(PixelClass c) const;

  // {"ids", "coverage", "visibility", "shading", "quantization", "background",
  //  "equal", "same_triangle"}; without ids "visibility" and "same_triangle" are
  // null and "note" says why.
  nlohmann::json toJson() const;
};

// Throws scene::InputError when the sizes differ, std::invalid_argument when an id
// buffer is neither empty nor width * height long.
DifferenceClasses differenceClasses(const scene::Image& a, const scene::Image& b);

}  // namespace phongdiff::compare
