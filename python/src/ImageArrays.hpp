#pragma once
// Images between numpy and core::Image. An image array is HxW (grey), HxWx3 (RGB, alpha 1)
// or HxWx4 (RGBA), row 0 at the top, of uint8 (v / 255, as a PNG is read), uint16
// (v / 65535), float32 or float64 (as given); any strides. Out: HxWx4 float32.
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "phongdiff/core/Image.hpp"

namespace phongdiff::python {

// Throws core::InputError naming `what` ("image a") and what was expected, for another
// dtype, shape or an empty or oversized array. Call with the GIL held.
core::Image imageFromArray(const pybind11::handle& array, const std::string& what);

pybind11::array_t<float> arrayFromImage(const core::Image& image);
// The triangle ids (HxW int32, -1 background) of an image that has them.
pybind11::array_t<std::int32_t> idsFromImage(const core::Image& image);

}  // namespace phongdiff::python
