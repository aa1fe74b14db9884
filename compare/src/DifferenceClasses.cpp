#include "phongdiff/compare/DifferenceClasses.hpp"

#include "PixelError.hpp"

namespace phongdiff::compare {

bool hasTriangleIds(const core::Image& a, const core::Image& b) {
  for (const core::Image* image : {&a, &b})
    if (image->primitive.empty() ||
        image->primitive.size() != static_cast<std::size_t>(image->width) * image->height)
      return false;
  return true;
}

PixelClass classifyPixel(const core::Image& a, const core::Image& b, int x, int y, bool ids) {
  const std::size_t i = static_cast<std::size_t>(y) * a.width + x;
  return classify(covered(a, x, y), covered(b, x, y), ids && a.primitive[i] != b.primitive[i],
                  pixelError(a.pixel(x, y), b.pixel(x, y)));
}

const Figures& DifferenceClasses::of(PixelClass c) const {
  switch (c) {
    case PixelClass::Coverage:
      return coverage;
    case PixelClass::Visibility:
      return visibility;
    case PixelClass::Shading:
      return shading;
    case PixelClass::Quantization:
      return quantization;
    case PixelClass::Background:
      return background;
    case PixelClass::Equal:
      break;
  }
  return equal;
}

nlohmann::json DifferenceClasses::toJson() const {
  nlohmann::json j;
  j["ids"] = ids;
  j["coverage"] = coverage.toJson();
  j["visibility"] = ids ? visibility.toJson() : nlohmann::json(nullptr);
  j["shading"] = shading.toJson();
  j["quantization"] = quantization.toJson();
  j["background"] = background.toJson();
  j["equal"] = equal.toJson();
  j["same_triangle"] = ids ? sameTriangle.toJson() : nlohmann::json(nullptr);
  j["covered_both"] = coveredBoth.toJson();
  if (!ids) j["note"] = kNoIdsNote;
  return j;
}

}  // namespace phongdiff::compare
