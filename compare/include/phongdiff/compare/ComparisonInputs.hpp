#pragma once
// The two files of `compare A B`, read at the same time. When both are common 8-bit PNGs
// (ByteImage.hpp) and the caller needs no float images, they are kept as bytes: a quarter of
// the memory, which on a 4096x4096 pair is most of the comparison's time (docs/compare-speed.md).
#include <optional>
#include <string>

#include "phongdiff/compare/ByteImage.hpp"
#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

struct ComparisonInputs {
  std::optional<ByteImage> bytesA, bytesB;  // both or neither
  // The float images; when read as bytes, of the files' sizes with no pixels.
  core::Image a, b;

  bool asBytes() const { return bytesA.has_value() && bytesB.has_value(); }
  // compare() of the bytes or of the float images: the same result either way.
  Comparison compareWith(const CompareOptions& options) const;
};

// `floats`: the float images are needed whatever the files are. Throws readImage's errors,
// A's before B's.
ComparisonInputs readComparisonInputs(const std::string& pathA, const std::string& pathB,
                                      bool floats);

}  // namespace phongdiff::compare
