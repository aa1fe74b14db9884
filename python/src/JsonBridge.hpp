#pragma once
// JSON between the libraries (nlohmann::json) and Python (dict, list, str, numbers), through
// Python's json module: the same text the command line writes, so a dict from the module is
// equal to the CLI's JSON loaded with json.load.
#include <pybind11/pybind11.h>
#include <nlohmann/json.hpp>

namespace phongdiff::python {

pybind11::object toPython(const nlohmann::json& j);
// Throws core::InputError(what + ...) when `o` is not JSON (a NaN, a set, an object).
nlohmann::json fromPython(const pybind11::handle& o, const std::string& what);

}  // namespace phongdiff::python
