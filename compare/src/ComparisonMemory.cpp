#include "phongdiff/compare/ComparisonMemory.hpp"

#include "phongdiff/core/MemoryBudget.hpp"

namespace phongdiff::compare {

namespace {

std::uint64_t perPixel(int width, int height, std::uint64_t bytes) {
  return core::MemoryBudget::product(static_cast<std::uint64_t>(width),
                                     static_cast<std::uint64_t>(height), bytes);
}

}  // namespace

std::uint64_t imageWriteNeed(int width, int height) {
  return perPixel(width, height, 32);
}

// Error maps (float per pixel and channel), the class buffers, the heatmap and the
// triptych of three images in 8-bit BGR.
std::uint64_t comparisonNeed(int width, int height) {
  return perPixel(width, height, 64);
}

std::uint64_t imageNeed(int width, int height) {
  return perPixel(width, height, 20);
}

}  // namespace phongdiff::compare
