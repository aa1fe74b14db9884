#include "phongdiff/software/MemoryNeed.hpp"

#include "phongdiff/core/MemoryBudget.hpp"

namespace phongdiff::software {

std::uint64_t memoryNeed(const scene::Scene& scene, Precision precision) {
  using core::MemoryBudget;
  const bool isFloat = precision == Precision::Float;
  // Per pixel: the returned RGBA float image with its triangle ids (20 B), and room for
  // the band buffers (depth, winner and ids, 12 B per pixel of a band), which each thread
  // that draws a band holds once: at most one frame's worth however many threads.
  // Per vertex: the converted attributes and the per-frame window position, binning row and
  // gouraud colour (80 B in float, 160 B in double). Per triangle: its band span (4 B).
  // Set-up triangles are not stored (a frame of 1M triangles in 525k vertices peaked at
  // 97 MiB for the whole process, scene included).
  const std::uint64_t perPixel = 36;
  const std::uint64_t perVertex = isFloat ? 96 : 176;
  const std::uint64_t perTriangle = 16;
  std::uint64_t vertices = 0;
  for (const scene::Object& o : scene.objects) vertices += o.mesh.positions.size();
  const std::uint64_t pixels =
      MemoryBudget::product(static_cast<std::uint64_t>(scene.image.width),
                            static_cast<std::uint64_t>(scene.image.height));
  return MemoryBudget::product(pixels, perPixel) + MemoryBudget::product(vertices, perVertex) +
         MemoryBudget::product(scene.triangleCount(), perTriangle);
}

}  // namespace phongdiff::software
