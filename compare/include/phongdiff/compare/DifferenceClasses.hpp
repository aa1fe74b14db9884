#pragma once
// Every differing pixel of two renders, sorted by its cause (docs/metrics.md,
// "Difference classes"), using the triangle-id buffers (core::Image::primitive).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>

#include "phongdiff/compare/Figures.hpp"
#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

// Half an 8-bit step: differences below it vanish when both images are written as PNG
// (unless they straddle a rounding boundary).
constexpr double kHalfStep = 0.5 / 255.0;

// In priority order: the first that applies wins. With e = max over R, G, B of the
// channel error (NaN/Inf -> 1) and "covered" = alpha > 0.5:
enum class PixelClass : std::uint8_t {
  Coverage,      // covered in one image only (fill rule, snapping, clipping)
  Visibility,    // covered in both, different triangle id (depth plane, ties); ids only
  Shading,       // covered in both, same triangle (or ids unknown), e >= kHalfStep
  Quantization,  // covered in both, same triangle (or ids unknown), 0 < e < kHalfStep
  Background,    // covered in neither, e > 0 (the backgrounds differ)
  Equal,         // e == 0 (and not coverage or visibility)
};
constexpr int kPixelClassCount = 6;

// Both images have one id per pixel (primitive.size() == width * height).
bool hasTriangleIds(const core::Image& a, const core::Image& b);

// The rules above for one pixel: its coverage in a and b, whether the ids differ (false
// without ids) and e. The one place the rules are written; compare() and classifyPixel use it.
constexpr PixelClass classify(bool coveredA, bool coveredB, bool otherTriangle, double e) {
  if (coveredA != coveredB) return PixelClass::Coverage;
  if (coveredA && otherTriangle) return PixelClass::Visibility;
  if (e == 0.0) return PixelClass::Equal;
  if (!coveredA) return PixelClass::Background;
  return e >= kHalfStep ? PixelClass::Shading : PixelClass::Quantization;
}

// `ids`: compare the triangle ids (pass hasTriangleIds(a, b)); without them a
// visibility difference lands in kShading or kQuantization.
PixelClass classifyPixel(const core::Image& a, const core::Image& b, int x, int y, bool ids);

struct DifferenceClasses {
  bool ids = false;  // both images had triangle ids; false: visibility is empty and
                     // its differences are in shading/quantization; same_triangle empty
  // Per class the figures over its pixels (coverage_mismatch is the class's pixels for
  // `coverage`, 0 elsewhere); the counts add up to the pixels compared.
  Figures coverage;
  Figures visibility;
  Figures shading;
  Figures quantization;
  Figures background;
  Figures equal;
  // Covered in both with the same triangle id, equal pixels included: the shading
  // accuracy of the pixels both renderers drew from the same triangle.
  Figures sameTriangle;
  // Covered in both, whatever the ids (visibility, shading, quantization and the covered
  // equal pixels): the shading error when the ids are unknown, the headline of a summary.
  Figures coveredBoth;

  const Figures& of(PixelClass c) const;

  // What a reader is told when there are no ids (toJson's "note", the report's).
  static constexpr const char* kNoIdsNote =
      "no triangle ids in one or both images: visibility differences are counted under "
      "shading or quantization";

  // {"ids", "coverage", "visibility", "shading", "quantization", "background", "equal",
  //  "same_triangle", "covered_both"}, each Figures::toJson(); without ids "visibility"
  //  and "same_triangle" are null and "note" says why.
  nlohmann::json toJson() const;
};

}  // namespace phongdiff::compare
