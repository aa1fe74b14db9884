#include "phongdiff/compare/ComparisonInputs.hpp"

#include <future>

#include "phongdiff/compare/ImageIO.hpp"

namespace phongdiff::compare {

namespace {

core::Image sizeOnly(const ByteImage& image) {
  core::Image out;
  out.width = image.width;
  out.height = image.height;
  return out;
}

}  // namespace

Comparison ComparisonInputs::compareWith(const CompareOptions& options) const {
  return asBytes() ? compare(*bytesA, *bytesB, options) : compare(a, b, options);
}

ComparisonInputs readComparisonInputs(const std::string& pathA, const std::string& pathB,
                                      bool floats) {
  ComparisonInputs in;
  if (floats) {
    // Each read's serial parts (header, allocation) overlap the other's decoding.
    std::future<core::Image> b = std::async(std::launch::async, readImage, pathB);
    in.a = readImage(pathA);
    in.b = b.get();
    return in;
  }
  std::future<std::optional<ByteImage>> b = std::async(std::launch::async, readByteImage, pathB);
  std::optional<ByteImage> bytesA = readByteImage(pathA);
  if (!bytesA) in.a = readImage(pathA);  // A's errors before any of B's
  std::optional<ByteImage> bytesB = b.get();
  if (!bytesB) in.b = readImage(pathB);
  if (bytesA && bytesB) {
    in.a = sizeOnly(*bytesA);
    in.b = sizeOnly(*bytesB);
    in.bytesA = std::move(bytesA);
    in.bytesB = std::move(bytesB);
  } else if (bytesA) {
    in.a = toImage(*bytesA);
  } else if (bytesB) {
    in.b = toImage(*bytesB);
  }
  return in;
}

}  // namespace phongdiff::compare
