// Pipeline<T>'s band rasterization (rasterization.md section 8): a band's triangles picked
// from the binning's spans, set up eight at a time with the AVX2 kernel, drawn in draw
// order (small ones straight from the setup lanes) into the band's depth and winners.
#include <algorithm>
#include <array>
#include <bit>

#include "BandSpansAvx2.hpp"
#include "Pipeline.hpp"
#include "PipelinePieces.hpp"
#include "TileRasterizer.hpp"
#include "TileRasterizerAvx2.hpp"
#include "TriangleSetupAvx2.hpp"

namespace phongdiff::software {

// One band's visibility. Each triangle binned here is set up here, into a small batch
// that stays in this core's cache: set-up triangles never travel between threads, and
// none is stored. A pixel's winner is written as the index of its triangle among the
// band's (out.ids). With the AVX2 kernel the unclipped triangles are set up eight at a
// time (the same bits: TriangleSetupAvx2.hpp); the others, and any group pending before
// them, keep draw order.
template <typename T>
template <SimdKernel K>
class Pipeline<T>::BandRasterizer {
 public:
  BandRasterizer(const Pipeline& frame, int band, BandBuffers& out)
      : frame_(frame),
        band_(band),
        ids_(out.ids),
        target_(targetOf(frame, band, out)),
        depthTest_(frame.options_.visibility == scene::Visibility::ZBuffer) {
    ids_.clear();
    TileRasterizer::clear(target_);
  }

  void run() {
    for (std::size_t c = 0; c < frame_.chunkBands_.size(); ++c) {
      if (band_ < frame_.chunkBands_[c][0] || band_ > frame_.chunkBands_[c][1]) continue;
      const std::size_t e = std::min(frame_.drawCount_, (c + 1) * kChunkSize);
      for (std::size_t block = c * kChunkSize; block < e; block += kBlock) {
        const std::array<int, 2>& reach = frame_.blockBands_[block / kBlock];
        if (band_ < reach[0] || band_ > reach[1]) continue;
        takeBlock(block, std::min(kBlock, e - block));
      }
    }
    if constexpr (kLanes) setUpGroup();
    if (n_ > 0) flush();
  }

 private:
  static constexpr bool kLanes = K == SimdKernel::Avx2;
  static constexpr int kBatch = 64;  // set-up triangles drawn at once

  static BandTarget targetOf(const Pipeline& frame, int band, BandBuffers& out) {
    const int y0 = band * kBandRows, y1 = std::min(y0 + kBandRows, frame.height_);
    const std::size_t pixels = static_cast<std::size_t>(y1 - y0) * frame.width_;
    out.depth.resize(pixels);
    out.winner.resize(pixels);
    return {frame.width_, y0, y1, out.depth.data(), out.winner.data()};
  }

  // The triangles of block [block, block + count) whose span holds the band, in draw order.
  void takeBlock(std::size_t block, std::size_t count) {
    if constexpr (!kLanes) {
      for (std::size_t k = 0; k < count; ++k) {
        const std::uint32_t span = frame_.spans_[block + k];
        if (spanFirst(span) <= band_ && band_ <= spanLast(span))
          setUpOne(static_cast<std::uint32_t>(block + k));
      }
    } else {
      std::uint64_t clipped = 0;
      std::uint64_t in = bandMaskAvx2(&frame_.spans_[block], count, band_, &clipped);
      // The block's object, where it has one (its index triples then in one array).
      const scene::TriangleRef first = frame_.refOf(static_cast<std::uint32_t>(block));
      const bool oneObject =
          frame_.drawOrder_.empty() &&
          frame_.refOf(static_cast<std::uint32_t>(block + count - 1)).object == first.object;
      const ObjectData& o = frame_.objects_[first.object];
      const glm::uvec3* triangles = o.triangles.data() + first.triangle;
      for (; in != 0; in &= in - 1) {
        const int k = std::countr_zero(in);
        const auto draw = static_cast<std::uint32_t>(block + static_cast<std::size_t>(k));
        if ((clipped >> k & 1u) != 0) {
          setUpGroup();
          setUpOne(draw);
        } else if (oneObject) {
          addToGroup(o, triangles[k], draw);
        } else {
          const scene::TriangleRef ref = frame_.refOf(draw);
          const ObjectData& ob = frame_.objects_[ref.object];
          addToGroup(ob, ob.triangles[ref.triangle], draw);
        }
      }
    }
  }

  // One triangle by the scalar setup: its pieces (several when clipped) into the batch.
  void setUpOne(std::uint32_t draw) {
    frame_.forEachSetUp(
        draw, [&]() -> RasterTriangle& { return tris_[n_]; },
        [&](std::int32_t id) {
          accept(id);
          if (++n_ == kBatch) flush();
        });
  }

  // An unclipped triangle into the group the lanes set up next.
  void addToGroup(const ObjectData& o, const glm::uvec3& idx, std::uint32_t draw) {
    for (int v = 0; v < 3; ++v) corners_[v][g_] = &o.screen[idx[v]].window;
    groupDraw_[static_cast<std::size_t>(g_)] = draw;
    if (++g_ == 8) setUpGroup();
  }

  void setUpGroup() {
    if (g_ == 0) return;
    if (n_ + 8 > kBatch) flush();
    // Each vertex window is followed by ScreenVertex's iw: the 16 bytes packWindows8Avx2 reads.
    static_assert(sizeof(ScreenVertex) >= sizeof(WindowVertex) + sizeof(float));
    for (int k = 0; k < 3; ++k)
      for (int i = g_; i < 8; ++i) corners_[k][i] = corners_[k][0];  // read, not set up
    packWindows8Avx2(corners_, group_);
    unsigned swapped = 0;
    const unsigned kept = setupTriangles8Avx2(group_, g_, frame_.width_, frame_.height_, &tris_[n_],
                                              &swapped, target_.y0, target_.y1, small_);
    keepGroup(kept, swapped);
    g_ = 0;
    if (n_ == kBatch) flush();
  }

  // The group's lanes in order: those setup kept join the batch (moved down over rejected
  // or small lanes), and a run of small ones is drawn at once after the triangles before it.
  void keepGroup(unsigned kept, unsigned swapped) {
    std::int32_t runLocal[8];  // the small lanes' places among the band's triangles
    const unsigned all = (1u << g_) - 1u;
    if (kept == all && small_.lanes == all) {
      // Every lane small (most groups of a fine mesh): their ids in one go.
      const std::size_t first = ids_.size();
      ids_.resize(first + static_cast<std::size_t>(g_));
      for (int i = 0; i < g_; ++i) {
        runLocal[i] = static_cast<std::int32_t>(first) + i;
        ids_[first + static_cast<std::size_t>(i)] = groupId(i, swapped);
      }
      drawSmall(all, runLocal);
      return;
    }
    const int base = n_;
    unsigned run = 0;
    for (int i = 0; i < g_; ++i) {
      if ((kept >> i & 1u) == 0) continue;
      const std::int32_t id = groupId(i, swapped);
      if ((small_.lanes >> i & 1u) != 0) {
        runLocal[i] = static_cast<std::int32_t>(ids_.size());
        ids_.push_back(id);
        run |= 1u << i;
        continue;
      }
      drawSmall(run, runLocal);
      run = 0;
      if (n_ != base + i) tris_[n_] = tris_[base + i];
      accept(id);
      ++n_;
    }
    drawSmall(run, runLocal);
  }

  std::int32_t groupId(int lane, unsigned swapped) const {
    return pieceId(groupDraw_[static_cast<std::size_t>(lane)], 0, (swapped >> lane & 1u) != 0);
  }

  // The small lanes in `run`, straight from the setup lanes, after the batch before them.
  void drawSmall(unsigned run, const std::int32_t (&runLocal)[8]) {
    if (run == 0) return;
    if (n_ > 0) flush();
    drawSmallTrianglesAvx2(small_, run, runLocal, depthTest_, target_);
  }

  // tris_[n_], set up, is the band's next triangle.
  void accept(std::int32_t id) {
    local_[static_cast<std::size_t>(n_)] = static_cast<std::int32_t>(ids_.size());
    ids_.push_back(id);
  }

  void flush() {
    const auto n = static_cast<std::size_t>(n_);
    TileRasterizer::rasterize<K>({tris_.data(), n}, {local_.data(), n}, depthTest_, target_);
    n_ = 0;
  }

  const Pipeline& frame_;
  const int band_;
  std::vector<std::int32_t>& ids_;
  const BandTarget target_;
  const bool depthTest_;  // z-buffer, else painter's order
  std::array<RasterTriangle, kBatch> tris_;
  std::array<std::int32_t, kBatch> local_;
  int n_ = 0;  // set-up triangles in the batch
  // The group of unclipped triangles the lanes set up next (kLanes only).
  const WindowVertex* corners_[3][8];
  std::array<std::uint32_t, 8> groupDraw_;
  int g_ = 0;
  WindowTriangles8 group_;
  SmallTriangles8 small_;
};

template <typename T>
template <SimdKernel K>
void Pipeline<T>::rasterizeBand(int band, BandBuffers& out) const {
  BandRasterizer<K>(*this, band, out).run();
}

// This file's members only: the class itself is instantiated in Pipeline.cpp.
template void Pipeline<float>::rasterizeBand<SimdKernel::Scalar>(int, BandBuffers&) const;
template void Pipeline<float>::rasterizeBand<SimdKernel::Avx2>(int, BandBuffers&) const;
template void Pipeline<double>::rasterizeBand<SimdKernel::Scalar>(int, BandBuffers&) const;
template void Pipeline<double>::rasterizeBand<SimdKernel::Avx2>(int, BandBuffers&) const;

}  // namespace phongdiff::software
