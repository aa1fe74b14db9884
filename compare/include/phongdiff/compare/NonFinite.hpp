#pragma once
// Pixels with a NaN or infinite channel. No renderer may write one for a scene the
// loader accepts; the command line and the Python module check every render before they
// hand it on.
#include <string>

#include "phongdiff/core/Image.hpp"

namespace phongdiff::compare {

long countNonFinitePixels(const core::Image& image);

// The loader accepts only scenes every renderer carries finitely: a non-finite pixel is a
// bug of ours (std::logic_error naming `renderer`), never handed on as a result.
void refuseNonFinite(const core::Image& image, const std::string& renderer);

}  // namespace phongdiff::compare
