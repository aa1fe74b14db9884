#pragma once
// Sums for one Figures, pixel by pixel, in double. Accumulators of disjoint pixel sets merge
// into the figures of their union; the merge order fixes the rounding of the sums, so callers
// merge in a fixed order (band by band, class by class) for results independent of threads.
#include <cmath>
#include <optional>

#include "phongdiff/compare/Figures.hpp"

namespace phongdiff::compare {

// One pixel's errors, as every figure needs them.
struct PixelSample {
  double error[3];        // channelError per R, G, B
  double signedError[3];  // channelSignedError per R, G, B
  double max;             // max of error
  bool mismatch;          // covered in one image only
  bool nonFinite;         // a NaN/Inf in a or b
  bool overThreshold;
};

class FigureAccumulator {
 public:
  void add(int x, int y, const PixelSample& s) {
    ++pixels_;
    for (int c = 0; c < 3; ++c) {
      sumSq_[c] += s.error[c] * s.error[c];
      sumAbs_[c] += s.error[c];
      sumSigned_[c] += s.signedError[c];
      max_[c] = std::max(max_[c], s.error[c]);
    }
    // Strictly greater: the first pixel in row-major order, then the first channel, wins.
    if (s.max > maxAll_) {
      maxAll_ = s.max;
      maxX_ = x;
      maxY_ = y;
      maxC_ = s.error[0] == s.max ? 0 : s.error[1] == s.max ? 1 : 2;
    }
    if (s.max > 0.0) {
      ++differing_;
      if (s.signedError[0] + s.signedError[1] + s.signedError[2] > 0.0) ++aBrighter_;
    }
    if (s.mismatch) ++mismatch_;
    if (s.nonFinite) ++nonFinite_;
    if (s.overThreshold) ++overThreshold_;
  }

  // Only the pixel count: a pixel with zero error and nothing to flag adds nothing else.
  void addEqual() { ++pixels_; }

  // The figures of this set and `other` together (disjoint sets). Ties of the largest error
  // go to the first in row-major order, so the place does not depend on the merge order.
  void merge(const FigureAccumulator& other) {
    pixels_ += other.pixels_;
    for (int c = 0; c < 3; ++c) {
      sumSq_[c] += other.sumSq_[c];
      sumAbs_[c] += other.sumAbs_[c];
      sumSigned_[c] += other.sumSigned_[c];
      max_[c] = std::max(max_[c], other.max_[c]);
    }
    if (other.maxAll_ > maxAll_ ||
        (other.maxAll_ == maxAll_ && other.maxC_ >= 0 && before(other, *this))) {
      maxAll_ = other.maxAll_;
      maxX_ = other.maxX_;
      maxY_ = other.maxY_;
      maxC_ = other.maxC_;
    }
    differing_ += other.differing_;
    aBrighter_ += other.aBrighter_;
    mismatch_ += other.mismatch_;
    nonFinite_ += other.nonFinite_;
    overThreshold_ += other.overThreshold_;
  }

  Figures finish() const {
    Figures f;
    f.pixels = pixels_;
    const double n = pixels_ > 0 ? static_cast<double>(pixels_) : 1.0;
    double sq = 0.0, abs = 0.0, sgn = 0.0;
    for (int c = 0; c < 3; ++c) {
      ChannelMetrics& m = f.perChannel[c];
      m.mse = sumSq_[c] / n;
      m.rmse = std::sqrt(m.mse);
      m.psnrDb = psnr(m.mse);
      m.maxAbsError = max_[c];
      m.meanAbsError = sumAbs_[c] / n;
      m.meanSignedError = sumSigned_[c] / n;
      sq += sumSq_[c];
      abs += sumAbs_[c];
      sgn += sumSigned_[c];
    }
    f.mse = sq / (3.0 * n);
    f.rmse = std::sqrt(f.mse);
    f.psnrDb = psnr(f.mse);
    f.maxAbsError = maxAll_;
    f.maxAbsErrorX = maxX_;
    f.maxAbsErrorY = maxY_;
    f.maxAbsErrorChannel = maxC_;
    f.meanAbsError = abs / (3.0 * n);
    f.meanSignedError = sgn / (3.0 * n);
    f.coverageMismatch = mismatch_;
    f.nonFinite = nonFinite_;
    f.differingPixels = differing_;
    f.aBrighterPixels = aBrighter_;
    f.overThresholdPixels = overThreshold_;
    return f;
  }

 private:
  static std::optional<double> psnr(double mse) {
    if (mse == 0.0) return std::nullopt;  // identical: PSNR is infinite, JSON has no infinity
    return 10.0 * std::log10(1.0 / mse);
  }

  // p's largest error comes before q's in row-major order (q may have none).
  static bool before(const FigureAccumulator& p, const FigureAccumulator& q) {
    if (q.maxC_ < 0) return true;
    if (p.maxY_ != q.maxY_) return p.maxY_ < q.maxY_;
    if (p.maxX_ != q.maxX_) return p.maxX_ < q.maxX_;
    return p.maxC_ < q.maxC_;
  }

  long pixels_ = 0;
  double sumSq_[3] = {0, 0, 0};
  double sumAbs_[3] = {0, 0, 0};
  double sumSigned_[3] = {0, 0, 0};
  double max_[3] = {0, 0, 0};
  double maxAll_ = 0.0;
  int maxX_ = -1, maxY_ = -1, maxC_ = -1;
  long differing_ = 0;
  long aBrighter_ = 0;
  long mismatch_ = 0;
  long nonFinite_ = 0;
  long overThreshold_ = 0;
};

}  // namespace phongdiff::compare
