// Pipeline<T>'s band pass (rasterization.md section 8): a band's triangles picked from the
// binning's spans, set up eight at a time, drawn in draw order (small ones straight from
// the setup lanes), then its winners' planes and the shading of its pixels.
#include <algorithm>
#include <array>
#include <bit>
#include <type_traits>

#include "BandSpansAvx2.hpp"
#include "BandWinners.hpp"
#include "PipelinePieces.hpp"
#include "PlaneSetupAvx2.hpp"
#include "TileRasterizerAvx2.hpp"
#include "TriangleSetupAvx2.hpp"
#include "phongdiff/software/BandShader.hpp"
#include "phongdiff/software/Pipeline.hpp"
#include "phongdiff/software/ShadingKernel.hpp"
#include "phongdiff/software/TileRasterizer.hpp"

namespace phongdiff::software {

template <typename T>
void Pipeline<T>::shadeWinners(std::span<const std::int32_t> ids, ShadeTriangle<T>* out) const {
  const scene::Shading shading = options_.shading;
  if constexpr (std::is_same_v<T, float>) {
    if (shadingKernel() == ShadingKernel::Avx2 && shading != scene::Shading::Flat) {
      // Unclipped winners eight at a time in lanes (PlaneSetupAvx2.hpp, the same bits); their
      // setup vertices are their own, in the order setup chose. Clipped ones (rare) as below.
      const bool gouraud = shading == scene::Shading::Gouraud;
      const int varyings = gouraud ? kGouraudVaryings : kPhongVaryings;
      const bool perspective = options_.interpolation == scene::Interpolation::Perspective;
      const bool relative = options_.planes == scene::Planes::Precise;
      const ScreenVertex* screen[3][8];
      const V3* attr[3][3][8] = {};
      PlaneInputs8 in;
      std::size_t start = 0;
      int g = 0;
      auto planesOfGroup = [&] {
        if (g == 0) return;
        packPlaneInputs8Avx2(screen, attr, g, varyings, perspective, in);
        planes8Avx2(in, g, varyings, relative, out + start);
        g = 0;
      };
      for (std::size_t k = 0; k < ids.size(); ++k) {
        const std::int32_t id = ids[k];
        const std::uint32_t draw = idDraw(id);
        if ((spans_[draw] & kClippedSpan) != 0) {
          planesOfGroup();
          shadeTriangle(id, out[k]);
          continue;
        }
        if (g == 0) start = k;
        const scene::TriangleRef ref = refOf(draw);
        const ObjectData& o = objects_[ref.object];
        const glm::uvec3 idx = o.triangles[ref.triangle];
        const std::array<int, 3> order = idOrder(id);
        for (int v = 0; v < 3; ++v) {
          const unsigned i = idx[order[v]];
          screen[v][g] = &o.screen[i];
          if (gouraud) {
            attr[kColour][v][g] = &o.lit[i];
          } else {
            attr[kPosition][v][g] = &o.positions[i];
            attr[kNormal][v][g] = &o.normals[i];
            attr[kColour][v][g] = &o.colour(i);
          }
        }
        out[k].flat = V3(T(0));
        out[k].object = static_cast<std::int32_t>(ref.object);
        out[k].primitive = primitiveOf(ref);
        if (++g == 8) planesOfGroup();
      }
      planesOfGroup();
      return;
    }
  }
  for (std::size_t k = 0; k < ids.size(); ++k) shadeTriangle(ids[k], out[k]);
}

template <typename T>
void Pipeline<T>::rasterizeBand(int band, BandBuffers& out) const {
  // Each triangle binned here is set up here, into a small batch that stays in this
  // core's cache: set-up triangles never travel between threads, and none is stored.
  // A pixel's winner is written as the index of its triangle among the band's.
  constexpr int kBatch = 64;
  std::array<RasterTriangle, kBatch> tris;
  std::array<std::int32_t, kBatch> local;
  int n = 0;
  std::vector<std::int32_t>& ids = out.ids;
  ids.clear();
  const int y0 = band * kBandRows, y1 = std::min(y0 + kBandRows, height_);
  const std::size_t pixels = static_cast<std::size_t>(y1 - y0) * width_;
  out.depth.resize(pixels);
  out.winner.resize(pixels);
  const BandTarget target{width_, y0, y1, out.depth.data(), out.winner.data()};
  TileRasterizer::clear(target);
  const bool depthTest = options_.visibility == scene::Visibility::ZBuffer;
  auto flush = [&] {
    TileRasterizer::rasterize({tris.data(), static_cast<std::size_t>(n)},
                              {local.data(), static_cast<std::size_t>(n)}, depthTest, target);
    n = 0;
  };
  auto accept = [&](std::int32_t id) {
    local[n] = static_cast<std::int32_t>(ids.size());
    ids.push_back(id);
  };
  // Unclipped triangles are set up eight at a time where the CPU has AVX2 (the same bits:
  // TriangleSetupAvx2.hpp); the others, and any pending group before them, keep draw order.
  const bool lanes = shadingKernel() == ShadingKernel::Avx2;
  WindowTriangles8 group;
  SmallTriangles8 small;
  // Each vertex window is followed by ScreenVertex's iw: the 16 bytes packWindows8Avx2 reads.
  static_assert(sizeof(ScreenVertex) >= sizeof(WindowVertex) + sizeof(float));
  const WindowVertex* corners[3][8];
  std::array<std::uint32_t, 8> groupDraw;
  int g = 0;
  auto setUpGroup = [&] {
    if (g == 0) return;
    if (n + 8 > kBatch) flush();
    for (int k = 0; k < 3; ++k)
      for (int i = g; i < 8; ++i) corners[k][i] = corners[k][0];  // read, not set up
    packWindows8Avx2(corners, group);
    unsigned swapped = 0;
    const unsigned kept =
        setupTriangles8Avx2(group, g, width_, height_, &tris[n], &swapped, y0, y1, small);
    const int base = n;
    // Lanes in order: a run of small ones is drawn at once, after the triangles before it.
    std::int32_t runLocal[8];  // the small lanes' places among the band's triangles
    unsigned run = 0;
    auto drawRun = [&] {
      if (run == 0) return;
      if (n > 0) flush();
      drawSmallTrianglesAvx2(small, run, runLocal, depthTest, target);
      run = 0;
    };
    const unsigned all = (1u << g) - 1u;
    if (kept == all && small.lanes == all) {
      // Every lane small (most groups of a fine mesh): their ids in one go.
      const std::size_t first = ids.size();
      ids.resize(first + static_cast<std::size_t>(g));
      for (int i = 0; i < g; ++i) {
        runLocal[i] = static_cast<std::int32_t>(first) + i;
        ids[first + static_cast<std::size_t>(i)] =
            pieceId(groupDraw[static_cast<std::size_t>(i)], 0, (swapped >> i & 1u) != 0);
      }
      run = all;
      drawRun();
      g = 0;
      return;
    }
    for (int i = 0; i < g; ++i) {
      if ((kept >> i & 1u) == 0) continue;
      const std::int32_t id =
          pieceId(groupDraw[static_cast<std::size_t>(i)], 0, (swapped >> i & 1u) != 0);
      if ((small.lanes >> i & 1u) != 0) {
        runLocal[i] = static_cast<std::int32_t>(ids.size());
        ids.push_back(id);
        run |= 1u << i;
        continue;
      }
      drawRun();
      if (n != base + i) tris[n] = tris[base + i];  // over a rejected or small lane
      accept(id);
      ++n;
    }
    drawRun();
    g = 0;
    if (n == kBatch) flush();
  };
  auto addToGroup = [&](const ObjectData& ob, const glm::uvec3& idx, std::uint32_t draw) {
    for (int v = 0; v < 3; ++v) corners[v][g] = &ob.screen[idx[v]].window;
    groupDraw[static_cast<std::size_t>(g)] = draw;
    if (++g == 8) setUpGroup();
  };
  for (std::size_t c = 0; c < chunkBands_.size(); ++c) {
    if (band < chunkBands_[c][0] || band > chunkBands_[c][1]) continue;
    const std::size_t e = std::min(drawCount_, (c + 1) * kChunkSize);
    for (std::size_t block = c * kChunkSize; block < e; block += kBlock) {
      const std::array<int, 2>& reach = blockBands_[block / kBlock];
      if (band < reach[0] || band > reach[1]) continue;
      const std::size_t count = std::min(kBlock, e - block);
      std::uint64_t in = 0, clipped = 0;
      if (lanes) {
        in = bandMaskAvx2(&spans_[block], count, band, &clipped);
      } else {
        for (std::size_t k = 0; k < count; ++k) {
          const std::uint32_t span = spans_[block + k];
          if (spanFirst(span) <= band && band <= spanLast(span)) in |= std::uint64_t{1} << k;
        }
      }
      // The block's object, where it has one (its index triples then in one array).
      const scene::TriangleRef first = refOf(static_cast<std::uint32_t>(block));
      const bool oneObject =
          drawOrder_.empty() &&
          refOf(static_cast<std::uint32_t>(block + count - 1)).object == first.object;
      const ObjectData& o = objects_[first.object];
      const glm::uvec3* triangles = o.triangles.data() + first.triangle;
      for (; in != 0; in &= in - 1) {
        const int k = std::countr_zero(in);
        const std::size_t i = block + static_cast<std::size_t>(k);
        const auto d = static_cast<std::uint32_t>(i);
        if (lanes && (clipped >> k & 1u) == 0) {
          if (oneObject) {
            addToGroup(o, triangles[k], d);
          } else {
            const scene::TriangleRef ref = refOf(d);
            addToGroup(objects_[ref.object], objects_[ref.object].triangles[ref.triangle], d);
          }
          continue;
        }
        if (lanes) setUpGroup();
        forEachSetUp(
            d, [&]() -> RasterTriangle& { return tris[n]; },
            [&](std::int32_t id) {
              accept(id);
              if (++n == kBatch) flush();
            });
      }
    }
  }
  setUpGroup();
  if (n > 0) flush();
}

template <typename T>
void Pipeline<T>::shadeBand(int band, BandBuffers& in, core::Image& image) const {
  // The planes of the band's winners only (a triangle crossing bands is set up once per
  // band), in the order the band's pixels first show them; the pixels are renumbered to
  // that list in the same pass.
  struct Scratch {
    std::vector<ShadeTriangle<T>> tris;
    std::vector<std::int32_t> slot;  // [local + 1]: the winner's place, kUnseenWinner, -1: none
    std::vector<std::int32_t> winners;
    std::vector<const ShadeTriangle<T>*> chunks;
  };
  thread_local Scratch scratch;
  std::vector<std::int32_t>& ids = in.ids;
  const int y0 = band * kBandRows, y1 = std::min(y0 + kBandRows, height_);
  const std::size_t pixels = static_cast<std::size_t>(y1 - y0) * width_;
  std::int32_t* winner = in.winner.data();
  scratch.slot.assign(ids.size() + 1, kUnseenWinner);
  scratch.slot[0] = -1;
  scratch.winners.resize(ids.size());
  const auto list = shadingKernel() == ShadingKernel::Avx2 ? listWinnersAvx2 : listWinners;
  const std::size_t listed =
      list(winner, pixels, scratch.slot.data(), ids.data(), scratch.winners.data(), 0);
  scratch.winners.resize(listed);
  ids.swap(scratch.winners);
  const std::size_t won = ids.size();
  if (scratch.tris.size() < won) scratch.tris.resize(won);
  shadeWinners(ids, scratch.tris.data());
  scratch.chunks.clear();
  for (std::size_t k = 0; k < won; k += std::size_t{1} << kChunkIdBits)
    scratch.chunks.push_back(scratch.tris.data() + k);
  const ShadeInputs<T> inputs{{scratch.chunks}, &terms_, eye_, background_};
  BandShader<T>::shade(inputs, options_.shading, options_.interpolation, y0, y1, winner, image);
}

// This file's members only: the class itself is instantiated in Pipeline.cpp.
template void Pipeline<float>::rasterizeBand(int, BandBuffers&) const;
template void Pipeline<double>::rasterizeBand(int, BandBuffers&) const;
template void Pipeline<float>::shadeBand(int, BandBuffers&, core::Image&) const;
template void Pipeline<double>::shadeBand(int, BandBuffers&, core::Image&) const;

}  // namespace phongdiff::software
