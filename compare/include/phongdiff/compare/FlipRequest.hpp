#pragma once
// ꟻLIP as part of compare() (Comparison.hpp): its settings and what compare() cannot see in
// the images themselves, which of the two is the reference and how each one's values are
// encoded (PixelEncoding.hpp).
#include <string>

#include "phongdiff/compare/FlipOptions.hpp"
#include "phongdiff/compare/PixelEncoding.hpp"

namespace phongdiff::compare {

enum class FlipReference { A, B };

struct FlipRequest {
  FlipOptions options;
  FlipReference reference = FlipReference::A;  // compare A B: A; check: the GL image
  PixelEncoding encodingA = PixelEncoding::Linear;
  PixelEncoding encodingB = PixelEncoding::Linear;
  std::string labelA, labelB;  // the images' names in messages ("" : "the reference image")
};

}  // namespace phongdiff::compare
