#include "phongdiff/compare/DifferenceClasses.hpp"

#include "FigureAccumulator.hpp"
#include "PixelError.hpp"
#include "phongdiff/compare/EdgeMask.hpp"

namespace phongdiff::compare {

namespace {

ClassFigures classFigures(const Figures& f) {
  ClassFigures c;
  c.pixels = f.pixels;
  c.mse = f.mse;
  c.rmse = f.rmse;
  c.psnr_db = f.psnr_db;
  c.max_abs_error = f.max_abs_error;
  c.max_abs_error_x = f.max_abs_error_x;
  c.max_abs_error_y = f.max_abs_error_y;
  c.max_abs_error_channel = f.max_abs_error_channel;
  c.mean_abs_error = f.mean_abs_error;
  return c;
}

std::int32_t idAt(const scene::Image& image, int x, int y) {
  return image.primitive[static_cast<std::size_t>(y) * image.width + x];
}

}  // namespace

bool hasTriangleIds(const scene::Image& a, const scene::Image& b) {
  for (const scene::Image* image : {&a, &b})
    if (image->primitive.empty() ||
        image->primitive.size() != static_cast<std::size_t>(image->width) * image->height)
      return false;
  return true;
}

PixelClass classifyPixel(const scene::Image& a, const scene::Image& b, int x, int y, bool ids) {
  const bool ca = covered(a, x, y), cb = covered(b, x, y);
  if (ca != cb) return PixelClass::kCoverage;
  if (ca && ids && idAt(a, x, y) != idAt(b, x, y)) return PixelClass::kVisibility;
  const double e = pixelError(a.pixel(x, y), b.pixel(x, y));
  if (e == 0.0) return PixelClass::kEqual;
  if (!ca) return PixelClass::kBackground;
  return e >= kHalfStep ? PixelClass::kShading : PixelClass::kQuantization;
}

nlohmann::json ClassFigures::toJson() const {
  nlohmann::json j;
  j["pixels"] = pixels;
  j["mse"] = mse;
  j["rmse"] = rmse;
  j["psnr_db"] = psnr_db ? nlohmann::json(*psnr_db) : nlohmann::json(nullptr);
  j["max_abs_error"] = max_abs_error;
  j["max_abs_error_at"] =
      maxAbsErrorAtJson(max_abs_error_x, max_abs_error_y, max_abs_error_channel);
  j["mean_abs_error"] = mean_abs_error;
  return j;
}

const ClassFigures& DifferenceClasses::of(PixelClass c) const {
  switch (c) {
    case PixelClass::kCoverage:
      return coverage;
    case PixelClass::kVisibility:
      return visibility;
    case PixelClass::kShading:
      return shading;
    case PixelClass::kQuantization:
      return quantization;
    case PixelClass::kBackground:
      return background;
    case PixelClass::kEqual:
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
  j["same_triangle"] = ids ? same_triangle.toJson() : nlohmann::json(nullptr);
  if (!ids)
    j["note"] =
        "no triangle ids in one or both images: visibility differences are counted under "
        "shading or quantization";
  return j;
}

DifferenceClasses differenceClasses(const scene::Image& a, const scene::Image& b) {
  requireSameSize(a, b);
  DifferenceClasses d;
  d.ids = hasTriangleIds(a, b);
  FigureAccumulator sums[kPixelClassCount], same;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const float* pa = a.pixel(x, y);
      const float* pb = b.pixel(x, y);
      double error[3];
      for (int c = 0; c < 3; ++c) error[c] = channelError(pa[c], pb[c]);
      const PixelClass k = classifyPixel(a, b, x, y, d.ids);
      sums[static_cast<int>(k)].add(x, y, error, false, false);
      // Same triangle: covered in both with equal ids, whatever the colour does.
      if (d.ids && k != PixelClass::kCoverage && k != PixelClass::kVisibility && covered(a, x, y))
        same.add(x, y, error, false, false);
    }
  }
  ClassFigures* out[kPixelClassCount] = {&d.coverage,     &d.visibility, &d.shading,
                                         &d.quantization, &d.background, &d.equal};
  for (int k = 0; k < kPixelClassCount; ++k) *out[k] = classFigures(sums[k].finish());
  d.same_triangle = classFigures(same.finish());
  return d;
}

}  // namespace phongdiff::compare
