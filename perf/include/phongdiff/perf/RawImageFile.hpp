#pragma once
// A render passed from one bench row's process to the next ones (the oracle's and
// llvmpipe's images, which the other rows are compared with): the bytes of
// scene::Image as they are, so that the comparison sees exactly the rendered floats.
#include <string>

#include "phongdiff/scene/Image.hpp"

namespace phongdiff::perf {

void writeRawImage(const std::string& path, const scene::Image& image);
// Throws std::runtime_error when the file is absent or not a whole raw image.
scene::Image readRawImage(const std::string& path);

}  // namespace phongdiff::perf
