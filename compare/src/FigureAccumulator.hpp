#pragma once
// Sums for one Figures, pixel by pixel, in double.
#include <cmath>
#include <optional>

#include "phongdiff/compare/Figures.hpp"

namespace phongdiff::compare {

class FigureAccumulator {
 public:
  void add(int x, int y, const double (&error)[3], bool mismatch, bool non_finite) {
    ++pixels_;
    for (int c = 0; c < 3; ++c) {
      sum_sq_[c] += error[c] * error[c];
      sum_abs_[c] += error[c];
      max_[c] = std::max(max_[c], error[c]);
      // Strictly greater: the first pixel in row-major order, then the first channel, wins.
      if (error[c] > max_all_) {
        max_all_ = error[c];
        max_x_ = x;
        max_y_ = y;
        max_c_ = c;
      }
    }
    if (mismatch) ++mismatch_;
    if (non_finite) ++non_finite_;
  }

  Figures finish() const {
    Figures f;
    f.pixels = pixels_;
    const double n = pixels_ > 0 ? static_cast<double>(pixels_) : 1.0;
    double sq = 0.0, abs = 0.0;
    for (int c = 0; c < 3; ++c) {
      ChannelMetrics& m = f.per_channel[c];
      m.mse = sum_sq_[c] / n;
      m.rmse = std::sqrt(m.mse);
      m.psnr_db = psnr(m.mse);
      m.max_abs_error = max_[c];
      m.mean_abs_error = sum_abs_[c] / n;
      sq += sum_sq_[c];
      abs += sum_abs_[c];
    }
    f.mse = sq / (3.0 * n);
    f.rmse = std::sqrt(f.mse);
    f.psnr_db = psnr(f.mse);
    f.max_abs_error = max_all_;
    f.max_abs_error_x = max_x_;
    f.max_abs_error_y = max_y_;
    f.max_abs_error_channel = max_c_;
    f.mean_abs_error = abs / (3.0 * n);
    f.coverage_mismatch = mismatch_;
    f.non_finite = non_finite_;
    return f;
  }

 private:
  static std::optional<double> psnr(double mse) {
    if (mse == 0.0) return std::nullopt;  // identical: PSNR is infinite, JSON has no infinity
    return 10.0 * std::log10(1.0 / mse);
  }

  long pixels_ = 0;
  double sum_sq_[3] = {0, 0, 0};
  double sum_abs_[3] = {0, 0, 0};
  double max_[3] = {0, 0, 0};
  double max_all_ = 0.0;
  int max_x_ = -1, max_y_ = -1, max_c_ = -1;
  long mismatch_ = 0;
  long non_finite_ = 0;
};

}  // namespace phongdiff::compare
