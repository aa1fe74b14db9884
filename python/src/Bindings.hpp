#pragma once
// The parts of the _phongdiff module, each defined in its own file.
#include <pybind11/pybind11.h>

namespace phongdiff::python {

void bindScene(pybind11::module_& m);
void bindRender(pybind11::module_& m);
void bindCompare(pybind11::module_& m);
void bindDiagnose(pybind11::module_& m);

}  // namespace phongdiff::python
