#pragma once
// One LDR-FLIP evaluation of two whole images (docs/flip.md, "Speed"): rows are decoded to
// linear RGB, toned into [0, 1], converted, filtered along the row into a ring of the last
// 2 r + 1 rows, and each output row is filtered down the ring and turned into its error. The
// image is cut into tiles: chunks of rows (a chunk starts r rows early) by strips of columns
// narrow enough that a strip's ring stays in a core's L2 cache (a strip reads r columns on
// either side). A pixel's value does not depend on the cut, nor on the thread that computes it.
#include <cstdint>
#include <memory>
#include <vector>

#include "FlipFilters.hpp"
#include "FlipKernels.hpp"
#include "phongdiff/compare/PixelEncoding.hpp"
#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

struct FlipSource {
  const core::Image* image;
  PixelEncoding encoding;
};

// How linear RGB is brought into [0, 1] for this evaluation (FlipKernels.hpp).
struct FlipToning {
  FlipTone tone = FlipTone::Clamp;
  float scale = 1.0f;            // 2^exposure
  const float* curve = nullptr;  // FlipTone::Curve's 6 coefficients
};

class FlipPass {
 public:
  FlipPass(FlipSource reference, FlipSource test, const FlipFilters& filters, int threads,
           const FlipKernels& kernels = flipKernels());
  ~FlipPass();
  FlipPass(const FlipPass&) = delete;
  FlipPass& operator=(const FlipPass&) = delete;

  // Writes each pixel's LDR-FLIP error under `toning` into out (width x height values), or
  // with keepLarger the larger of it and what out holds. The threads' buffers are kept for the
  // next call (HDR-FLIP calls it once per exposure).
  void run(const FlipToning& toning, std::vector<float>& out, bool keepLarger);

  // The bytes run() allocates per thread beside `out`, and the threads it runs on.
  static std::uint64_t workingBytes(int width, const FlipFilters& filters);
  static int threadsFor(int width, int height, const FlipFilters& filters, int threads);

 private:
  struct Tile {
    int x0, x1, y0, y1;  // output columns and rows
  };
  struct Worker;
  void runTile(Worker& w, const Tile& tile, const FlipToning& toning, std::vector<float>& out,
               bool keepLarger) const;

  FlipSource sources_[2];
  const FlipFilters& filters_;
  const FlipKernels& kernels_;
  int width_, height_;
  int pad_;    // filters_.maxRadius()
  int strip_;  // columns of a tile, a multiple of 8
  float cmax_, pccmax_;
  std::vector<Tile> tiles_;
  int threads_;
  std::vector<std::unique_ptr<Worker>> workers_;
};

}  // namespace phongdiff::compare
