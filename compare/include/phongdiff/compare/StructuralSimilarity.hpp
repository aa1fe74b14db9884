#pragma once
// Structural similarity (SSIM, Wang et al. 2004) of two renders, as docs/metrics.md defines
// it: per channel, scikit-image 0.19's structural_similarity(a, b, gaussian_weights=True,
// sigma=1.5, use_sample_covariance=False, data_range=1.0), then the mean over R, G, B.
//
// - Window: the 11-tap Gaussian of sigma 1.5 (radius 5 = int(3.5 sigma + 0.5)), weights
//   exp(-x^2 / (2 sigma^2)) normalised to sum 1, applied separably (rows, then columns).
// - Border: the image is mirrored about its edge for the filter (d c b a | a b c d). Only
//   the map's outer 5 pixels see mirrored values; the cropped means below never do.
// - Per pixel: S = (2 ma mb + C1)(2 cov + C2) / ((ma^2 + mb^2 + C1)(va + vb + C2)) with the
//   Gaussian-weighted means, population variances and covariance; C1 = 0.01^2, C2 = 0.03^2.
// - The channel's SSIM is the mean of S over the pixels at least 5 from every edge.
// Alpha is ignored: a background pixel is compared by its RGB like any other. Values are used
// as they are (no clamping); a NaN/Inf RGB value makes the result NaN.
#include <array>
#include <vector>

#include "phongdiff/compare/ByteImage.hpp"
#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

// Smaller images have no pixel 5 from every edge; scikit-image refuses them too.
inline constexpr int kSsimMinSide = 11;

struct SsimOptions {
  int threads = 0;   // 0: one per hardware thread; the result does not depend on it
  bool map = false;  // fill SsimResult::map
  // Same size as the images, or nullptr: pixels whose R is > 0.5 are left out of the means
  // (their values still enter their neighbours' windows); all left out: the result is NaN.
  const core::Image* mask = nullptr;
};

struct SsimResult {
  double ssim = 0.0;                   // mean of per_channel
  std::array<double, 3> perChannel{};  // R, G, B
  // With SsimOptions::map: width x height values, row-major, row 0 at the top; each the mean
  // over R, G, B of S at that pixel (border pixels included, though the means leave them out).
  std::vector<float> map;
};

// Throws core::InputError("image sizes differ: ...") when the sizes differ and
// core::InputError when a side is below kSsimMinSide.
SsimResult structuralSimilarityDetailed(const core::Image& a, const core::Image& b,
                                        const SsimOptions& options = {});

// structuralSimilarityDetailed(a, b, options).ssim
double structuralSimilarity(const core::Image& a, const core::Image& b,
                            const SsimOptions& options = {});

// The same of two 8-bit images: bit for bit the result on toImage() of them.
SsimResult structuralSimilarityDetailed(const ByteImage& a, const ByteImage& b,
                                        const SsimOptions& options = {});
double structuralSimilarity(const ByteImage& a, const ByteImage& b,
                            const SsimOptions& options = {});

}  // namespace phongdiff::compare
