#include "phongdiff/software/MemoryNeed.hpp"

#include "phongdiff/scene/MemoryBudget.hpp"

namespace phongdiff::software {

std::uint64_t memoryNeed(const scene::Scene& scene, Precision precision) {
  using scene::MemoryBudget;
  const bool isFloat = precision == Precision::Float;
  // Per pixel: depth and winner buffers (8 B) and the returned RGBA float image with
  // its triangle ids (20 B), with room for the band scratch. Per vertex: the converted
  // attributes and the per-frame window position, codes and gouraud colour (80 B in
  // float, 160 B in double). Per triangle: its band bins (about 4.5 B). Set-up triangles
  // are not stored (a frame of 1M triangles in 525k vertices peaked at 97 MiB for the
  // whole process, scene included).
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
