#pragma once
// Interpolation planes in eight AVX2 lanes (PlaneSetupAvx2.cpp, compiled with -mavx2): what
// Pipeline<float>::planes builds with PlaneSetup<float>, bit for bit, for eight triangles at
// once. Call only where avx2Supported().
#include "phongdiff/software/ShadeTriangle.hpp"

namespace phongdiff::software {

// Eight triangles' plane inputs, SoA, in setup vertex order k = 0..2, lane i = triangle i.
// Lanes at or past the count given to planes8Avx2 are computed and discarded: they may hold
// any bits, but finite normal values (a copy of lane 0, say) keep denormal and NaN operands,
// which some CPUs handle in microcode, out of the lanes.
struct PlaneInputs8 {
  alignas(32) float x[3][8], y[3][8];  // ScreenVertex<float>::x, y of setup vertex k
  alignas(32) float oow[3][8];         // 1/w (perspective) or 1 (affine), per vertex
  // [varying a][component c][vertex k][lane]: the varying itself, not yet times oow. Only
  // a >= firstVarying is read.
  alignas(32) float value[3][3][3][8];
};

// For lanes i < count (count <= 8): out[i].oow, out[i].originX, out[i].originY and
// out[i].attr[a][c] for a in [firstVarying, 3) and c in 0..2, exactly as Pipeline<float>::planes
// writes them with PlaneSetup<float>(x, y, relative): the plane of value * oow (one rounded
// multiply per vertex) for each attribute, and of oow itself. No other byte of out[] is written,
// and nothing at out[count] or past it. firstVarying is kColour (gouraud) or 0 (phong); out needs
// only the alignment of ShadeTriangle<float>.
void planes8Avx2(const PlaneInputs8& in, int count, int firstVarying, bool relative,
                 ShadeTriangle<float>* out);

}  // namespace phongdiff::software
