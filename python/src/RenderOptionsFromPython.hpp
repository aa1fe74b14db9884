#pragma once
// The render options of the Python functions, by the command line's words.
#include <string>

#include <pybind11/pybind11.h>

#include "phongdiff/scene/RenderOptions.hpp"
#include "phongdiff/scene/RendererKind.hpp"

namespace phongdiff::python {

struct PythonRenderOptions {
  scene::RenderOptions options;
  std::string backend = "llvmpipe";
};

// From a dict {shader, terms, interp, visibility, planes, coordinates, glsl_pow, backend,
// threads}; any key may be absent. Throws core::InputError naming the key and its words.
PythonRenderOptions renderOptionsFrom(const pybind11::dict& d);

scene::RendererKind rendererKindFrom(const std::string& word);

}  // namespace phongdiff::python
