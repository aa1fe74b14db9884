// Pipeline<T>'s binning (rasterization.md section 8): each triangle's band span, from its
// vertices' snapped rows (in lanes with the AVX2 kernel), and the bands each block of
// kBlock triangles and each chunk reach.
#include <algorithm>
#include <array>
#include <limits>

#include "BandSpansAvx2.hpp"
#include "Pipeline.hpp"
#include "PipelinePieces.hpp"

namespace phongdiff::software {

template <typename T>
bool Pipeline<T>::clippedRowSpan(std::uint32_t draw, int& first, int& last) const {
  // The union of what setup makes of the pieces.
  first = height_;
  last = -1;
  RasterTriangle r;
  forEachSetUp(
      draw, [&]() -> RasterTriangle& { return r; },
      [&](std::int32_t) {
        first = std::min(first, r.minY);
        last = std::max(last, r.maxY);
      });
  return first <= last;
}

template <typename T>
std::uint32_t Pipeline<T>::bandSpan(std::uint32_t draw) const {
  const scene::TriangleRef ref = refOf(draw);
  const ObjectData& o = objects_[ref.object];
  const glm::uvec3 idx = o.triangles[ref.triangle];
  const std::int32_t y0 = o.fixedY[idx.x], y1 = o.fixedY[idx.y], y2 = o.fixedY[idx.z];
  int first = 0, last = -1;
  std::uint32_t clipped = 0;
  if (y0 != kOutsideFixedY && y1 != kOutsideFixedY && y2 != kOutsideFixedY) {
    // Unclipped (every outcode 0): the rows setupTriangle will find (it may still drop the
    // triangle).
    const PixelRows rows = pixelRows(std::min({y0, y1, y2}), std::max({y0, y1, y2}), height_);
    first = rows.first;
    last = rows.last;
  } else {
    // Clipped, or culled by forEachPiece (rare): setup of the pieces says.
    clippedRowSpan(draw, first, last);
    clipped = kClippedSpan;
  }
  if (first > last) return kNoSpan;  // not drawn, or below or above the framebuffer
  return static_cast<std::uint32_t>(first / kBandRows) |
         static_cast<std::uint32_t>(last / kBandRows) << 16 | clipped;
}

template <typename T>
template <SimdKernel K>
void Pipeline<T>::binChunk(std::size_t c) {
  const std::size_t b = c * kChunkSize;
  const std::size_t e = std::min(drawCount_, b + kChunkSize);
  if (!drawOrder_.empty() || K == SimdKernel::Scalar) {
    for (std::size_t i = b; i < e; ++i) spans_[i] = bandSpan(static_cast<std::uint32_t>(i));
  } else {
    // The objects' triangles in their own order: the lanes take each object's part of the
    // chunk, and leave the triangles that need clipping to bandSpan.
    std::array<std::uint32_t, kChunkSize> needScalar;
    for (const ObjectData& o : objects_) {
      const auto first = static_cast<std::size_t>(o.firstPrimitive);
      const std::size_t from = std::max(b, first), to = std::min(e, first + o.triangles.size());
      if (from >= to) continue;
      const BandSpanInput in{o.triangles.data() + (from - first), to - from, o.fixedY.data(),
                             height_, kBandShift};
      const std::size_t n = bandSpansAvx2(in, &spans_[from], needScalar.data());
      for (std::size_t k = 0; k < n; ++k)
        spans_[from + needScalar[k]] = bandSpan(static_cast<std::uint32_t>(from + needScalar[k]));
    }
  }
  // The bands each block of kBlock reaches, which a band checks before the block's spans,
  // and the chunk's.
  std::array<int, 2 * kChunkSize / kBlock> range;
  if constexpr (K == SimdKernel::Avx2) {
    blockBandsAvx2(&spans_[b], e - b, range.data());
  } else {
    for (std::size_t block = b; block < e; block += kBlock) {
      int l = std::numeric_limits<std::int32_t>::max(), h = -1;
      for (std::size_t i = block; i < std::min(e, block + kBlock); ++i)
        if (spanFirst(spans_[i]) <= spanLast(spans_[i])) {
          l = std::min(l, spanFirst(spans_[i]));
          h = std::max(h, spanLast(spans_[i]));
        }
      range[2 * ((block - b) / kBlock)] = l;
      range[2 * ((block - b) / kBlock) + 1] = h;
    }
  }
  std::array<int, 2> chunk{std::numeric_limits<std::int32_t>::max(), -1};
  for (std::size_t block = b; block < e; block += kBlock) {
    const std::size_t k = 2 * ((block - b) / kBlock);
    blockBands_[block / kBlock] = {range[k], range[k + 1]};
    chunk = {std::min(chunk[0], range[k]), std::max(chunk[1], range[k + 1])};
  }
  chunkBands_[c] = chunk;
}

// This file's members only: the class itself is instantiated in Pipeline.cpp.
template void Pipeline<float>::binChunk<SimdKernel::Scalar>(std::size_t);
template void Pipeline<float>::binChunk<SimdKernel::Avx2>(std::size_t);
template void Pipeline<double>::binChunk<SimdKernel::Scalar>(std::size_t);
template void Pipeline<double>::binChunk<SimdKernel::Avx2>(std::size_t);

}  // namespace phongdiff::software
