#pragma once
// PNG through libpng itself, with its error handler turned into our InputError and its
// warnings silenced, so that the user sees only phongdiff's one line; the header is read
// first so that the memory decoding needs is within the budget before it is allocated.
#include <string>

#include "phongdiff/scene/Image.hpp"

namespace phongdiff::compare {

// `bytes` is the whole file. Every colour type and bit depth: grey becomes R = G = B,
// a palette its colours, tRNS an alpha channel; values are divided by 255 or 65535 (no
// gamma applied); alpha is 1 when the file has none. Throws scene::InputError.
scene::Image decodePng(const std::string& bytes, const std::string& path);

}  // namespace phongdiff::compare
