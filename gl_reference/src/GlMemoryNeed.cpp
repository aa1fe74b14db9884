#include "phongdiff/gl_reference/GlMemoryNeed.hpp"

#include "phongdiff/core/MemoryBudget.hpp"

namespace phongdiff::gl_reference {

std::uint64_t glMemoryNeed(const scene::Scene& scene) {
  using core::MemoryBudget;
  // The context, llvmpipe and its JIT: about 100 MiB before the first draw.
  const std::uint64_t context = std::uint64_t(128) << 20;
  // FBO 24 B, readback 20 B and the returned image 20 B per pixel (measured 47 B in all).
  const std::uint64_t perPixel = 64;
  // Vertex buffers, the id map and the driver's copies (measured 90 B per triangle).
  const std::uint64_t perTriangle = 128;
  const std::uint64_t pixels =
      MemoryBudget::product(static_cast<std::uint64_t>(scene.image.width),
                            static_cast<std::uint64_t>(scene.image.height));
  return context + MemoryBudget::product(pixels, perPixel) +
         MemoryBudget::product(scene.triangleCount(), perTriangle);
}

}  // namespace phongdiff::gl_reference
