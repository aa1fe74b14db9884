#pragma once
// Binning's band spans in eight AVX2 lanes (BandSpansAvx2.cpp, compiled with -mavx2): for
// consecutive triangles of one mesh, what Pipeline::binChunk computes for each, bit for bit.
// Call only where avx2Supported().
#include <cstddef>
#include <cstdint>
#include <limits>

#include <glm/vec3.hpp>

namespace phongdiff::software {

// The fixedY of a vertex outside the frustum or not finite: no vertex inside (window y in
// [0, height]) snaps to it.
inline constexpr std::int32_t kOutsideFixedY = std::numeric_limits<std::int32_t>::min();

struct BandSpanInput {
  const glm::uvec3* triangles;  // n triangles' vertex indices
  std::size_t n;
  // Per vertex: snapToFixed(window y) where the vertex is inside the frustum (outcode 0),
  // else kOutsideFixedY.
  const std::int32_t* fixedY;
  int height;     // framebuffer rows
  int bandShift;  // log2 of the rows per band
};

// span[i] = first band | last band << 16 of the rows pixelRows gives for triangle i, or
// 1 (first 1 > last 0) for none, where the three vertices are inside the frustum. The
// indices of the others (to be clipped, culled, or not finite) go to needScalar in order,
// their span left for the caller; returns their count.
std::size_t bandSpansAvx2(const BandSpanInput& in, std::uint32_t* span, std::uint32_t* needScalar);

// For each block of 64 spans from span (the last may be shorter: count in all), the least
// first and the greatest last band of those that draw something (first <= last), into
// range[2 b] and range[2 b + 1]; (INT32_MAX, -1) for a block of none.
void blockBandsAvx2(const std::uint32_t* span, std::size_t count, int* range);

// Bit i set where span[i] (i < count <= 64) reaches `band`: first <= band <= last, with the
// last band in bits 16..30; in *flagged, those of them whose bit 31 (the caller's flag) is set.
std::uint64_t bandMaskAvx2(const std::uint32_t* span, std::size_t count, int band,
                           std::uint64_t* flagged);

}  // namespace phongdiff::software
