#include "phongdiff/software/MemoryNeed.hpp"

#include "phongdiff/scene/MemoryBudget.hpp"

namespace phongdiff::software {

std::uint64_t memoryNeed(const scene::Scene& scene, Precision precision) {
  using scene::MemoryBudget;
  const bool isFloat = precision == Precision::Float;
  // Per pixel: depth and winner buffers (8 B) and the returned RGBA float image with
  // its triangle ids (20 B), with room for the per-band bins. Per triangle: the
  // converted vertices, clip-space copies and set-up triangles (measured 540 B in float
  // and 780 B in double on a 2M-triangle sphere).
  const std::uint64_t perPixel = 36;
  const std::uint64_t perTriangle = isFloat ? 640 : 960;
  const std::uint64_t pixels =
      MemoryBudget::product(static_cast<std::uint64_t>(scene.image.width),
                            static_cast<std::uint64_t>(scene.image.height));
  return MemoryBudget::product(pixels, perPixel) +
         MemoryBudget::product(scene.triangleCount(), perTriangle);
}

}  // namespace phongdiff::software
