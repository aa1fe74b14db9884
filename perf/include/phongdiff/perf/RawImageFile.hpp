#pragma once
// A render passed from one bench row's process to the next ones (the oracle's and
// llvmpipe's images, which the other rows are compared with): the bytes of
// core::Image as they are, so that the comparison sees exactly the rendered floats.
#include <string>

#include "phongdiff/core/Image.hpp"

namespace phongdiff::perf {

void writeRawImage(const std::string& path, const core::Image& image);
// Throws std::runtime_error when the file is absent or not a whole raw image.
core::Image readRawImage(const std::string& path);

}  // namespace phongdiff::perf
