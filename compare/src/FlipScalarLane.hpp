#pragma once
// The one-float lane of the ꟻLIP kernels (FlipKernelImpl.hpp): plain float arithmetic and
// the C library's powf, as the reference computes each pixel. Its AVX2 twin is
// FlipAvx2Lane.hpp. In an unnamed namespace, so that what a translation unit instantiates
// with it stays in that unit.
#include <cmath>

namespace phongdiff::compare {

namespace {

struct ScalarLane {
  using Value = float;
  using Mask = bool;
  static constexpr int kWidth = 1;
  static float load(const float* p) { return *p; }
  static void store(float* p, float v) { *p = v; }
  static float mulAdd(float a, float b, float c) { return a * b + c; }  // two roundings
  // The reference's Max / Min macros: x > y ? x : y and x > y ? y : x (a NaN x gives y, resp. y).
  static float max(float x, float y) { return x > y ? x : y; }
  static float min(float x, float y) { return x > y ? y : x; }
  static float abs(float x) { return std::fabs(x); }
  static float sqrt(float x) { return std::sqrt(x); }
  static float pow(float x, float y) { return std::pow(x, y); }
  static bool less(float x, float y) { return x < y; }
  static bool greater(float x, float y) { return x > y; }
  static float select(bool m, float a, float b) { return m ? a : b; }
};

}  // namespace

}  // namespace phongdiff::compare
