#pragma once
// Interpolation planes in eight AVX2 lanes (PlaneSetupAvx2.cpp, compiled with -mavx2): what
// Pipeline<float>::planes builds with PlaneSetup<float>, bit for bit, for eight triangles at
// once. Call only where avx2Supported().
#include "ShadeTriangle.hpp"
#include "TriangleSetup.hpp"

namespace phongdiff::software {

// Eight triangles' plane inputs, SoA, in setup vertex order k = 0..2, lane i = triangle i.
// Lanes at or past the count given to planes8Avx2 are computed and discarded: they may hold
// any bits, but finite normal values (a copy of lane 0, say) keep denormal and NaN operands,
// which some CPUs handle in microcode, out of the lanes.
struct PlaneInputs8 {
  alignas(32) float x[3][8], y[3][8];  // ScreenVertex<float>::x(), y() of setup vertex k
  alignas(32) float oow[3][8];         // 1/w (perspective) or 1 (affine), per vertex
  // [varying a][component c][vertex k][lane]: the varying itself, not yet times oow. Only
  // a < varyings is read.
  alignas(32) float value[3][3][3][8];
};

// For lanes i < count (count <= 8): out[i].oow, out[i].originX, out[i].originY and
// out[i].attr[a][c] for a in [0, varyings) and c in 0..2, exactly as Pipeline<float>::planes
// writes them with PlaneSetup<float>(x, y, relative): the plane of value * oow (one rounded
// multiply per vertex) for each attribute, and of oow itself. No other byte of out[] is written,
// and nothing at out[count] or past it. varyings is kGouraudVaryings or kPhongVaryings; out needs
// only the alignment of ShadeTriangle<float>. Bit for bit where every NaN among the inputs is the
// default NaN (0xFFC00000, the only one arithmetic makes): where two NaNs of different payloads
// meet in a + or *, which one propagates depends on how the compiler ordered the operands, in
// the scalar code as here, so a result's payload may differ (never its NaN-ness).
void planes8Avx2(const PlaneInputs8& in, int count, int varyings, bool relative,
                 ShadeTriangle<float>* out);

// Fills `out` from the set-up vertices of count triangles (1 <= count <= 8): screen[k][i] is
// setup vertex k of triangle i (its 16 bytes: window x, y, z and iw) and
// attr[a][k][i] its varying a, for a < varyings (12 bytes read, none past them). oow is
// iw where perspective, else 1. Lanes at and past count get lane 0's inputs; their pointers
// are not read. Transposed in registers and written with full-width stores, so that
// planes8Avx2's loads of `out` are forwarded from the stores (scalar stores of the same
// floats make those loads wait until the stores retire).
void packPlaneInputs8Avx2(const ScreenVertex<float>* const (&screen)[3][8],
                          const scene::Vec3<float>* const (&attr)[3][3][8], int count, int varyings,
                          bool perspective, PlaneInputs8& out);

}  // namespace phongdiff::software
