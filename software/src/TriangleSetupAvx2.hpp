#pragma once
// Triangle setup in eight AVX2 lanes (TriangleSetupAvx2.cpp, compiled with -mavx2): what
// setupTriangle writes, bit for bit, for eight triangles at once. Call only where
// avx2Supported().
#include "TriangleSetup.hpp"

namespace phongdiff::software {

// Input: 8 triangles as SoA: x[k][lane], y[k][lane], z[k][lane] for vertex k = 0..2 (window
// coordinates).
struct WindowTriangles8 {
  alignas(32) float x[3][8], y[3][8], z[3][8];
};

// Sets up lanes 0..count-1 (count <= 8; other lanes ignored, out[count..7] not written).
// Returns a bit mask: bit i set where setupTriangle would return true for lane i; for those
// lanes out[i] is exactly what setupTriangle writes (at index i, not packed: the caller
// compacts) and bit i of *swapped is set where its order is {1,0,2} (else {0,1,2}). out[i] of
// a rejected lane below count may be written with anything. Lanes with a snapped coordinate
// outside [-2^30, 2^30 - 1] (beyond about +-4.19 million pixels), NaN or infinite, go to
// setupTriangle itself.
unsigned setupTriangles8Avx2(const WindowTriangles8& in, int count, int width, int height,
                             RasterTriangle* out, unsigned* swapped);

// The small triangles of a group, drawn without their RasterTriangle (drawSmallTrianglesAvx2):
// accepted lanes whose values fit in int32 (int32Edges) and whose box, within band rows
// [y0, y1), is at most 4 x 4 pixels. Sample j = dx + 4 dy is pixel (minX + dx, ys + dy),
// ys = max(minY, y0), at index pixel + dy * width + dx of the band's buffers: bit j of mask
// says the triangle covers it (covers()), z[j] is its depth as the visibility pass computes
// it, clamp(planeDepth).
struct SmallTriangles8 {
  alignas(32) float z[16][8];
  alignas(32) std::int32_t pixel[8];  // (ys - y0) * width + minX
  alignas(32) std::uint32_t mask[8];
  unsigned lanes;  // bit i: lane i is small (its out[i] is not written)
};

// setupTriangles8Avx2, and the small lanes for the band of rows [y0, y1).
unsigned setupTriangles8Avx2(const WindowTriangles8& in, int count, int width, int height,
                             RasterTriangle* out, unsigned* swapped, int y0, int y1,
                             SmallTriangles8& small);

// Fills `out` from the vertices at v[k][lane] (each pointer with 16 readable bytes: a
// WindowVertex followed by at least 4 more), transposed in registers and written with
// full-width stores, so that setupTriangles8Avx2's loads of them are forwarded from the
// stores (eight triangles' 72 scalar stores make those loads wait until the stores retire).
void packWindows8Avx2(const WindowVertex* const (&v)[3][8], WindowTriangles8& out);

}  // namespace phongdiff::software
