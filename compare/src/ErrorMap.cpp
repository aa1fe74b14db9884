#include "phongdiff/compare/ErrorMap.hpp"

#include <algorithm>

#include "phongdiff/compare/Comparison.hpp"

namespace phongdiff::compare {

float ErrorMap::maxError() const {
  return error.empty() ? 0.0f : *std::max_element(error.begin(), error.end());
}

ErrorMap errorMap(const core::Image& a, const core::Image& b) {
  return compare(a, b, {.ssim = false}).errors;
}

}  // namespace phongdiff::compare
