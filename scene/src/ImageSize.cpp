#include "phongdiff/scene/ImageSize.hpp"

#include <string>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/scene/Limits.hpp"

namespace phongdiff::scene {

void setImageSize(Scene& scene, int width, int height) {
  constexpr int kSide = limits::kMaxImageSide;
  if (width < 1 || height < 1 || width > kSide || height > kSide)
    throw core::InputError("image size " + std::to_string(width) + "x" + std::to_string(height) +
                           ": expected 1.." + std::to_string(kSide) + " pixels each way");
  scene.image.width = width;
  scene.image.height = height;
  Camera& c = scene.camera;
  if (c.aspectFromImage) {
    const double halfWidth = 0.5 * (c.top - c.bottom) * width / height;
    c.left = -halfWidth;
    c.right = halfWidth;
  }
}

}  // namespace phongdiff::scene
